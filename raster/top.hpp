// The span-buffer rasteriser: command fetch from the four banks, setup, span walk, N span
// insertion units, and the fill unit writing the frame to banks M1..M3.
//
// Two partitions of one pipeline (`mode`):
//   mode 0, everything in the FPGA: the host writes screen-space triangles; the rasteriser
//     sets them up, inserts their spans and fills.
//   mode 1, setup and span insertion on the host: the host writes shading records and each
//     line's visible spans (computed by the same C++ in the value domain); the rasteriser
//     loads them and fills. The frames are the same bits.
// Bank words are in docs/banks.md. Every stage counts its busy, stalled and idle cycles.
#pragma once

#include <array>
#include <string>

#include "hls/reg_fifo.hpp"
#include "raster/command_fetch.hpp"
#include "raster/counters.hpp"
#include "raster/fill_unit.hpp"
#include "raster/insert_unit.hpp"
#include "raster/setup_units.hpp"
#include "raster/walker_unit.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct raster_control {
  hls::uint<1, D> start;
  hls::uint<1, D> mode;                         // 0: all in hardware; 1: fill only
  hls::uint<C::triangle_bits, D> triangles;     // mode 0: triangles; mode 1: shading records
  hls::uint<16, D> entries;                     // mode 1: span database entries
  hls::uint<19, D> command_base;                // first word of the command list in every bank
  frame_constants<C, D> constants;
  HLS_FIELDS(start, mode, triangles, entries, command_base, constants)
};

template <class C, bool Serial>
struct setup_of {
  template <class D>
  using type = std::conditional_t<Serial, setup_serial<C, D>, setup_parallel<C, D>>;
};


template <class C, bool Serial, class D>
struct raster_top : hls::block<D> {
  using bit = hls::uint<1, D>;
  using V = hls::value_domain;
  using lists = command_lists<C>;
  static constexpr int N = C::insert_units;
  static constexpr int unit_bits = std::max(1, hls::clog2(N));
  using unit_index = hls::uint<unit_bits, D>;

  HLS_STATES(top_phase, idle, clear, build, load_records, load_entries, fill, done);

  hls::in<raster_control<C, D>> control{this, "control"};
  hls::out<raster_status<C, D>> status{this, "status"};
  hls::out<std::array<bank_request<D>, bank_count>> bank{this, "bank"};
  hls::in<std::array<hls::uint<32, D>, bank_count>> bank_rdata{this, "bank_rdata"};

  hls::instance<command_fetch<C, D>> fetch{this, "fetch"};
  hls::instance<typename setup_of<C, Serial>::template type<D>> setup{this, "setup"};
  hls::instance<span_walker<C, D>> walker{this, "walker"};
  hls::instance<span_filler<C, D>> filler{this, "filler"};
  std::array<hls::instance<hls::reg_fifo<span<C, D>, 4, D>>, N> queues = make_queues(std::make_index_sequence<N>{});
  std::array<hls::instance<span_inserter<C, D>>, N> inserters = make_inserters(std::make_index_sequence<N>{});
  hls::instance<raster_counters<C, D>> counters{this, "counters"};

  hls::reg<hls::uint<3, D>> state{this, "state", top_phase::idle};
  hls::reg<bit> mode{this, "mode", 0_c};
  hls::reg<triangle_id<C, D>> limit{this, "limit"};
  hls::reg<hls::uint<16, D>> entry_limit{this, "entry_limit"};
  hls::reg<hls::uint<19, D>> base{this, "base"};
  hls::reg<frame_constants<C, D>> constants{this, "constants"};
  hls::reg<triangle_id<C, D>> record_index{this, "record_index"};
  // Readout for the fill.
  hls::reg<hls::uint<C::y_bits + 1, D>> request_line{this, "request_line"};
  hls::reg<hls::uint<C::y_bits + 1, D>> stream_line{this, "stream_line"};

  std::string module_name() const override {
    return std::string("raster_") + C::name + (Serial ? "_serial_setup" : "_parallel_setup");
  }
  std::string purpose() const override {
    return std::string("span-buffer rasteriser, ") + C::name + " configuration, " + (Serial ? "serial" : "parallel") +
           " setup, " + std::to_string(N) + " insertion units, " + std::to_string(C::lanes) + "-lane fill";
  }
  std::string timing() const override { return "a frame from control_start to status_done; see status_cycles"; }

  template <std::size_t... I>
  auto make_inserters(std::index_sequence<I...>) {
    return std::array<hls::instance<span_inserter<C, D>>, N>{
        hls::instance<span_inserter<C, D>>(this, "inserter_" + std::to_string(I))...};
  }
  template <std::size_t... I>
  auto make_queues(std::index_sequence<I...>) {
    return std::array<hls::instance<hls::reg_fifo<span<C, D>, 4, D>>, N>{
        hls::instance<hls::reg_fifo<span<C, D>, 4, D>>(this, "queue_" + std::to_string(I))...};
  }

  template <class F>
  void for_each_inserter(F&& f) {
    for (int u = 0; u < N; ++u) f(u, *inserters[static_cast<std::size_t>(u)]);
  }

 protected:
  void behaviour() override {
    // Each child ticks once the inputs that flow forward to it are set, and before its
    // outputs are read; what flows back (the readies) is set after the child that reads it
    // has ticked, as a valid/ready handshake between siblings needs (the child takes its
    // inputs when this behaviour ends, and the cycle model's first pass runs it on the
    // inputs of the cycle before).
    const auto& ctl = static_cast<const raster_control<C, D>&>(control);
    const bit starting = (at(top_phase::idle) | at(top_phase::done)) & ctl.start;
    start_frame(starting, ctl);
    const bit clearing = at(top_phase::clear);
    const bit filling = at(top_phase::fill);

    fetch_list(clearing);
    const typename command_fetch<C, D>::item_words complete = fetch->item.data;
    const bit triangle_in = set_up(unpack<input_triangle<C, D>>(complete), unpack<shading_record<C, D>>(complete));
    const bit span_taken = route_spans();
    const auto insertion = insert_spans(unpack<loaded_entry<C, D>>(complete), clearing, filling);
    // The item is taken by setup (a triangle), the fill's table (a record) or its line's
    // insertion unit (an entry).
    const bit consume = triangle_in | (at(top_phase::load_records) & fetch->item.valid) | insertion.load_taken;
    fetch->item.ready = consume;
    const bit item_fire = read_out(filling, insertion.requested);
    request_banks(filling);
    const auto units = insertion_units();
    change_phase(filling, units);

    count(starting, triangle_in, span_taken, consume, item_fire, units);
  }

 private:
  bit at(top_phase s) const { return state == s; }

  // Unit u of N holds the span databases of the lines y with y mod N = u.
  static unit_index unit_of(const auto& line) { return hls::wrap<hls::uint<unit_bits>>(line); }
  static bit is_unit(const unit_index& unit, int u) { return (N == 1) ? bit(1_c) : bit(unit == unit_index(u)); }

  static stage_activity<D> activity(const bit& busy, const bit& stalled) {
    stage_activity<D> a;
    a.busy = busy;
    a.stalled = stalled;
    return a;
  }

  // Start: latch the control registers and clear the span databases (the counters start
  // from zero with the same `starting`).
  void start_frame(const bit& starting, const raster_control<C, D>& ctl) {
    hls::when(starting, [&] {
      mode.next = ctl.mode;
      limit.next = ctl.triangles;
      entry_limit.next = ctl.entries;
      base.next = ctl.command_base;
      constants.next = ctl.constants;
      state.next = hls::uint<3, D>(top_phase::clear);
    });
    hls::when(at(top_phase::clear), [&] {
      record_index.next = 0_c;
      state.next = hls::select(mode, hls::uint<3, D>(top_phase::load_records), hls::uint<3, D>(top_phase::build));
    });
  }

  // The command fetch reads the list of the phase: triangles (build), then in mode 1
  // records and entries.
  void fetch_list(const bit& clearing) {
    fetch->list = hls::select(at(top_phase::build), hls::uint<2, D>(lists::triangles),
                              hls::select(at(top_phase::load_records), hls::uint<2, D>(lists::records),
                                          hls::select(at(top_phase::load_entries), hls::uint<2, D>(lists::entries),
                                                      hls::uint<2, D>(lists::none))));
    fetch->clear = clearing;
    fetch->triangles = limit;
    fetch->entries = entry_limit;
    fetch->base = base;
    fetch->bank_rdata = bank_rdata;
    fetch.tick();
  }

  // A fetched triangle into setup, and setup's records to the walker and, as shading
  // records, into the fill's triangle table; in mode 1 the fetched records go straight into
  // the table. Returns whether setup took a triangle.
  bit set_up(const input_triangle<C, D>& triangle, const shading_record<C, D>& record) {
    const bit loading_record = at(top_phase::load_records) & fetch->item.valid;
    setup->in.valid = fetch->item.valid & at(top_phase::build);
    setup->in.data = triangle;
    setup.tick();
    tagged_record<C, D> tagged;
    tagged.rec = setup->out.data;
    tagged.id = record_index;
    walker->in.valid = setup->out.valid;
    walker->in.data = tagged;
    walker.tick();
    setup->out.ready = walker->in.ready;
    const bit record_out = setup->out.valid & walker->in.ready;
    filler->table_write = record_out;
    filler->table_id = record_index;
    filler->table_data = shading_of<C>(setup->out.data);
    hls::when(loading_record, [&] {
      filler->table_write = 1_c;
      filler->table_data = record;
    });
    hls::when(record_out | loading_record, [&] { record_index.next = hls::wrap<triangle_id<C, V>>(record_index + 1_c); });
    return setup->in.fire();
  }

  // The walker's spans to the queue of their line's unit. Returns whether one was taken.
  bit route_spans() {
    const auto unit = unit_of(walker->out.data.y);
    bit taken = 0_c;
    for (int u = 0; u < N; ++u) {
      auto& q = queues[static_cast<std::size_t>(u)];
      const bit mine = is_unit(unit, u);
      q->push.valid = walker->out.valid & mine;
      q->push.data = walker->out.data;
      q.tick();
      hls::when(mine & q->push.ready, [&] { taken = 1_c; });
    }
    walker->out.ready = taken;
    return taken;
  }

  struct inserted {
    bit load_taken;  // a loaded entry (mode 1) went to its unit
    bit requested;   // a line's readout was requested
  };

  // Each insertion unit takes the spans of its queue, the loaded entries of its lines
  // (mode 1) and the readout's requests for its lines (one line at a time, at most N ahead
  // of the line being streamed).
  inserted insert_spans(const loaded_entry<C, D>& loaded, const bit& clearing, const bit& filling) {
    inserted r{0_c, 0_c};
    const auto load_unit = unit_of(loaded.y);
    const auto request_unit = unit_of(request_line);
    const bit may_request = filling & (request_line < hls::constant<C::height>{}) &
                            (request_line < (stream_line + hls::constant<N>{}));
    for (int u = 0; u < N; ++u) {
      auto& ins = *inserters[static_cast<std::size_t>(u)];
      auto& q = queues[static_cast<std::size_t>(u)];
      ins.spans.valid = q->pop.valid;
      ins.spans.data = q->pop.data;
      ins.clear = clearing;
      ins.load.valid = at(top_phase::load_entries) & fetch->item.valid & is_unit(load_unit, u);
      ins.load.data = loaded;
      ins.request.valid = may_request & is_unit(request_unit, u);
      ins.request.data = hls::wrap<hls::uint<std::max(1, hls::clog2(C::height / N))>>(request_line >> hls::clog2(N));
      inserters[static_cast<std::size_t>(u)].tick();
      q->pop.ready = ins.spans.ready;
      hls::when(ins.load.valid & ins.load.ready, [&] { r.load_taken = 1_c; });
      hls::when(ins.request.valid & ins.request.ready, [&] { r.requested = 1_c; });
    }
    return r;
  }

  // Readout: request lines in order from their units, stream their entries to the fill.
  // Returns whether the fill took an entry.
  bit read_out(const bit& filling, const bit& requested) {
    const auto stream_unit = unit_of(stream_line);
    fill_item<C, D> item;
    item.y = hls::wrap<line_y<C, V>>(stream_line);
    bit item_valid = 0_c, item_last = 0_c;
    for_each_inserter([&](int u, auto& ins) {
      hls::when(filling & is_unit(stream_unit, u), [&] {
        item.entry = ins.entries.data.entry;
        item_valid = ins.entries.valid;
        item_last = ins.entries.data.last;
      });
    });
    hls::when(requested, [&] { request_line.next = hls::wrap<hls::uint<C::y_bits + 1>>(request_line + 1_c); });
    filler->spans.valid = item_valid;
    filler->spans.data = item;
    filler->constants = constants;
    filler->texture_rdata = bank_rdata[0];
    filler.tick();
    for_each_inserter([&](int u, auto& ins) { ins.entries.ready = filling & is_unit(stream_unit, u) & filler->spans.ready; });
    const bit item_fire = item_valid & filler->spans.ready;
    hls::when(item_fire & item_last, [&] { stream_line.next = hls::wrap<hls::uint<C::y_bits + 1>>(stream_line + 1_c); });
    return item_fire;
  }

  // Banks: the fetch reads all four; the fill reads texels from M0 and writes M1...
  void request_banks(const bit& filling) {
    std::array<bank_request<D>, bank_count> requests = fetch->bank;
    hls::when(filling, [&] {
      requests[0] = filler->texture;
      for (int b = 0; b < frame_banks<C>; ++b) requests[static_cast<std::size_t>(b + 1)] = filler->frame[b];
    });
    bank = requests;
  }

  struct units_state {
    bit idle;          // every insertion unit
    bit queues_empty;  // every queue ahead of them
    bit dropped;       // a unit dropped a span this cycle
    hls::uint<8, D> peak;
  };

  units_state insertion_units() {
    units_state s{1_c, 1_c, 0_c, hls::uint<8, D>(0_c)};
    for_each_inserter([&](int, auto& ins) {
      s.idle = s.idle & ins.idle;
      hls::when(ins.dropped, [&] { s.dropped = 1_c; });
      hls::when(ins.peak > s.peak, [&] { s.peak = hls::wrap<hls::uint<8>>(ins.peak); });
    });
    for (auto& q : queues) s.queues_empty = s.queues_empty & q->empty;
    return s;
  }

  // Phase changes: build (or load) until every item is fetched and everything downstream
  // of it has drained into the span databases, then fill until the last line has streamed.
  void change_phase(const bit& filling, const units_state& units) {
    const bit fetched_all = fetch->done;
    auto to_fill = [&] {
      state.next = hls::uint<3, D>(top_phase::fill);
      request_line.next = 0_c;
      stream_line.next = 0_c;
    };
    hls::when(at(top_phase::build) & fetched_all & (record_index == limit) & walker->idle & units.queues_empty & units.idle, to_fill);
    hls::when(at(top_phase::load_records) & fetched_all, [&] { state.next = hls::uint<3, D>(top_phase::load_entries); });
    hls::when(at(top_phase::load_entries) & fetched_all & units.idle, to_fill);
    hls::when(filling & (stream_line == hls::constant<C::height>{}) & filler->idle, [&] {
      state.next = hls::uint<3, D>(top_phase::done);
    });
  }

  // The counters take the cycle's events last, once every child has ticked.
  void count(const bit& starting, const bit& triangle_in, const bit& span_taken, const bit& consume, const bit& item_fire,
             const units_state& units) {
    raster_events<C, D> e;
    e.start = starting;
    e.running = !at(top_phase::idle) & !at(top_phase::done);
    e.building = at(top_phase::clear) | at(top_phase::build) | at(top_phase::load_records) | at(top_phase::load_entries);
    e.filling = at(top_phase::fill);
    e.done = at(top_phase::done);
    e.triangle = triangle_in;
    e.span = walker->out.valid & span_taken;
    e.span_dropped = units.dropped;
    e.visible_span = item_fire;
    e.db_peak = units.peak;
    e.pixels = filler->pixels;
    e.textured_pixels = filler->textured_pixels;
    e.fetch = activity(fetch->busy, fetch->item.valid & !consume);
    e.setup = activity(!setup->in.ready | setup->out.valid, setup->out.valid & !setup->out.ready);
    e.walk = activity(!walker->idle, walker->out.valid & !span_taken);
    // The insertion units and the fill have no next stage that could stall them.
    e.insert = activity(!units.idle | !units.queues_empty, 0_c);
    e.fill = activity(at(top_phase::fill) & !filler->idle, 0_c);
    counters->events = e;
    counters.tick();
    status = counters->status;
  }
};

}  // namespace tailor::raster
