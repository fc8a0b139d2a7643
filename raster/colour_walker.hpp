// The colour pipeline's span walker: one setup record at a time into its spans, one line a
// cycle, each span with the record's planes and shading (a depth-buffered fill keeps no
// triangle table: a span carries what the fill needs).
#pragma once

#include <string>

#include "raster/shade.hpp"
#include "raster/spans.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct colour_span {
  line_y<C, D> y;
  pixel_x<C, D> x0, x1;  // inclusive
  shading_record<C, D> look;
  HLS_FIELDS(y, x0, x1, look)
};

template <class C, class D>
struct colour_walker : hls::block<D> {
  using bit = hls::uint<1, D>;
  hls::stream_in<triangle_record<C, D>> in{this, "record"};
  hls::stream_out<colour_span<C, D>> out{this, "span"};
  hls::out<bit> idle{this, "idle"};
  hls::reg<triangle_record<C, D>> record{this, "current"};
  hls::reg<walk_state<C, D>> walk{this, "walk"};
  hls::reg<bit> busy{this, "busy", 0_c};

  std::string module_name() const override { return std::string("colour_walker_") + C::name; }
  std::string source_header() const override { return "raster/colour_walker.hpp"; }
  std::string purpose() const override { return "walks a triangle's edges line by line into spans that carry its planes"; }
  std::string timing() const override { return "one line per cycle; a record is taken when the last line is done"; }

 protected:
  void behaviour() override {
    const auto& t = static_cast<const triangle_record<C, D>&>(record);
    const auto& w = static_cast<const walk_state<C, D>&>(walk);
    bit nonempty;
    const auto s = walk_span<C>(t, w, triangle_id<C, D>(0_c), nonempty);
    const bit finished = walk_done<C>(t, w);
    colour_span<C, D> cs;
    cs.y = s.y;
    cs.x0 = s.x0;
    cs.x1 = s.x1;
    cs.look = shading_of<C>(t);
    out.valid = busy & !finished & nonempty;
    out.data = cs;
    in.ready = (!busy) | finished;
    idle = !busy;
    const bit advance = busy & !finished & ((!nonempty) | out.ready);
    hls::when(advance, [&] { walk.next = walk_next<C>(t, w); });
    hls::when(busy & finished, [&] { busy.next = 0_c; });
    hls::when(in.fire(), [&] {
      record.next = in.data;
      walk.next = walk_start<C>(in.data, [](const auto& a, const auto& b) { return a * b; });
      busy.next = in.data.valid;
    });
  }
};

}  // namespace tailor::raster
