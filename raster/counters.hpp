// The rasteriser's counters: what a frame did (triangles, spans, pixels) and, as
// InfiniteReality's pipeline statistics do, each stage's busy, stalled and idle cycles.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::raster {

using namespace hls::literals;

// Cycle counts of one stage: busy (working), stalled (work waiting on the next stage),
// idle (nothing to do) while the rasteriser runs.
template <class D>
struct stage_cycles {
  hls::uint<32, D> busy, stalled, idle;
  HLS_FIELDS(busy, stalled, idle)
};

template <class C, class D>
struct raster_status {
  hls::uint<1, D> done;
  hls::uint<32, D> cycles;
  hls::uint<32, D> triangles, spans, spans_dropped, visible_spans, pixels, textured_pixels;
  hls::uint<8, D> db_peak;
  hls::uint<32, D> build_cycles, fill_cycles;  // in the build or load phase, in the fill phase
  stage_cycles<D> fetch, setup, walk, insert, fill;
  HLS_FIELDS(done, cycles, triangles, spans, spans_dropped, visible_spans, pixels, textured_pixels, db_peak,
             build_cycles, fill_cycles, fetch, setup, walk, insert, fill)
};

// What one stage does in a cycle: it has work (busy), and that work waits on the next stage
// (stalled).
template <class D>
struct stage_activity {
  hls::uint<1, D> busy, stalled;
  HLS_FIELDS(busy, stalled)
};

// The rasteriser's events in one cycle.
template <class C, class D>
struct raster_events {
  hls::uint<1, D> start;     // a frame starts: every count from zero
  hls::uint<1, D> running;   // neither idle nor done
  hls::uint<1, D> building;  // clearing, building or loading
  hls::uint<1, D> filling;
  hls::uint<1, D> done;
  hls::uint<1, D> triangle, span, span_dropped, visible_span;  // one each, taken this cycle
  hls::uint<8, D> db_peak;                                     // most entries a line holds now
  hls::uint<32, D> pixels, textured_pixels;                    // the fill's own counts
  stage_activity<D> fetch, setup, walk, insert, fill;
  HLS_FIELDS(start, running, building, filling, done, triangle, span, span_dropped, visible_span, db_peak, pixels,
             textured_pixels, fetch, setup, walk, insert, fill)
};

template <class C, class D>
struct raster_counters : hls::block<D> {
  using bit = hls::uint<1, D>;

  hls::in<raster_events<C, D>> events{this, "event"};
  hls::out<raster_status<C, D>> status{this, "status"};  // the counts with this cycle's events
  hls::reg<raster_status<C, D>> counts{this, "counts"};

  std::string module_name() const override { return std::string("raster_counters_") + C::name; }
  std::string source_header() const override { return "raster/counters.hpp"; }
  std::string purpose() const override {
    return "the rasteriser's counters: triangles, spans and pixels of a frame, each stage's busy, stalled and idle cycles";
  }
  std::string timing() const override { return "status holds the counts with this cycle's events (no register between)"; }

 protected:
  void behaviour() override {
    const auto& e = static_cast<const raster_events<C, D>&>(events);
    raster_status<C, D> next = counts;
    hls::when(e.start, [&] { next = raster_status<C, D>{}; });
    hls::name(next, "base");  // the counts this cycle adds to: zero at a start
    auto count = [&](hls::uint<32, D>& c, const bit& when_true, const auto&... what) {
      hls::when(when_true, [&] { c = hls::name(hls::wrap<hls::uint<32>>(c + 1_c), what..., "_counted"); });
    };
    auto stage = [&](stage_cycles<D>& s, const stage_activity<D>& a, const char* what) {
      count(s.busy, e.running & a.busy & !a.stalled, what, "_busy");
      count(s.stalled, e.running & a.stalled, what, "_stalled");
      count(s.idle, e.running & !a.busy & !a.stalled, what, "_idle");
    };
    count(next.cycles, e.running, "cycles");
    count(next.build_cycles, e.building, "build_cycles");
    count(next.fill_cycles, e.filling, "fill_cycles");
    count(next.triangles, e.triangle, "triangles");
    count(next.spans, e.span, "spans");
    count(next.spans_dropped, e.span_dropped, "spans_dropped");
    count(next.visible_spans, e.visible_span, "visible_spans");
    next.pixels = e.pixels;
    next.textured_pixels = e.textured_pixels;
    hls::when(e.db_peak > next.db_peak, [&] { next.db_peak = e.db_peak; });
    stage(next.fetch, e.fetch, "fetch");
    stage(next.setup, e.setup, "setup");
    stage(next.walk, e.walk, "walk");
    stage(next.insert, e.insert, "insert");
    stage(next.fill, e.fill, "fill");
    next.done = e.done;
    counts.next = next;
    status = next;
  }
};

}  // namespace tailor::raster
