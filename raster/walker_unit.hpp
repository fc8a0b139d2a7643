// The span walker: turns one setup record at a time into its spans, one line a cycle.
#pragma once

#include <string>

#include "raster/spans.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct tagged_record {
  triangle_record<C, D> rec;  // (not `record`: a port's member of that name would hide it)
  triangle_id<C, D> id;
  HLS_FIELDS(rec, id)
};

template <class C, class D>
struct span_walker : hls::block<D> {
  using bit = hls::uint<1, D>;
  hls::stream_in<tagged_record<C, D>> in{this, "record"};
  hls::stream_out<span<C, D>> out{this, "span"};
  hls::out<bit> idle{this, "idle"};
  hls::reg<triangle_record<C, D>> record{this, "current"};
  hls::reg<triangle_id<C, D>> id{this, "id"};
  hls::reg<walk_state<C, D>> walk{this, "walk"};
  hls::reg<bit> busy{this, "busy", 0_c};

  std::string module_name() const override { return std::string("span_walker_") + C::name; }
  std::string source_header() const override { return "raster/walker_unit.hpp"; }
  std::string purpose() const override { return "walks a triangle's edges line by line into spans"; }
  std::string timing() const override { return "one line per cycle; a record is taken when the last line is done"; }

 protected:
  void behaviour() override {
    const auto& t = static_cast<const triangle_record<C, D>&>(record);
    const auto& w = static_cast<const walk_state<C, D>&>(walk);
    bit nonempty;
    const auto s = walk_span<C>(t, w, static_cast<const triangle_id<C, D>&>(id), nonempty);
    const bit finished = walk_done<C>(t, w);
    out.valid = busy & !finished & nonempty;
    out.data = s;
    in.ready = (!busy) | finished;
    idle = !busy;
    const bit advance = busy & !finished & ((!nonempty) | out.ready);
    hls::when(advance, [&] { walk.next = walk_next<C>(t, w); });
    hls::when(busy & finished, [&] { busy.next = 0_c; });
    hls::when(in.fire(), [&] {
      record.next = in.data.rec;
      id.next = in.data.id;
      walk.next = walk_start<C>(in.data.rec, [](const auto& a, const auto& b) { return a * b; });
      busy.next = in.data.rec.valid;
    });
  }
};

}  // namespace tailor::raster
