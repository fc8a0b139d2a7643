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
#include "raster/fill_unit.hpp"
#include "raster/insert_unit.hpp"
#include "raster/packing.hpp"
#include "raster/setup_units.hpp"
#include "raster/walker_unit.hpp"

namespace tailor::raster {

using namespace hls::literals;

inline constexpr int bank_count = 4;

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
  static constexpr int N = C::insert_units;
  static constexpr int triangle_words = packed_words<input_triangle<C, V>>;
  static constexpr int triangle_groups = (triangle_words + bank_count - 1) / bank_count;
  static constexpr int record_words = packed_words<shading_record<C, V>>;
  static constexpr int record_groups = (record_words + bank_count - 1) / bank_count;
  static constexpr int group_bits = hls::clog2(std::max(triangle_groups, record_groups) + 1);
  static_assert(packed_words<loaded_entry<C, V>> <= bank_count, "a span database entry must fit one bank group");

  static constexpr int idle_state = 0, clear_state = 1, build_state = 2, load_records_state = 3, load_entries_state = 4,
                       fill_state = 5, done_state = 6;

  hls::in<raster_control<C, D>> control{this, "control"};
  hls::out<raster_status<C, D>> status{this, "status"};
  hls::out<std::array<bank_request<D>, bank_count>> bank{this, "bank"};
  hls::in<std::array<hls::uint<32, D>, bank_count>> bank_rdata{this, "bank_rdata"};

  hls::instance<typename setup_of<C, Serial>::template type<D>> setup{this, "setup"};
  hls::instance<span_walker<C, D>> walker{this, "walker"};
  hls::instance<span_filler<C, D>> filler{this, "filler"};
  std::array<hls::instance<hls::reg_fifo<span<C, D>, 4, D>>, N> queues = make_queues(std::make_index_sequence<N>{});
  std::array<hls::instance<span_inserter<C, D>>, N> inserters = make_inserters(std::make_index_sequence<N>{});

  hls::reg<hls::uint<3, D>> state{this, "state", hls::constant<idle_state>{}};
  hls::reg<bit> mode{this, "mode", 0_c};
  hls::reg<triangle_id<C, D>> limit{this, "limit"};
  hls::reg<hls::uint<16, D>> entry_limit{this, "entry_limit"};
  hls::reg<hls::uint<19, D>> base{this, "base"};
  hls::reg<frame_constants<C, D>> constants{this, "constants"};
  // Command fetch: bank groups of the item being read.
  hls::reg<hls::uint<16, D>> fetch_index{this, "fetch_index"};
  hls::reg<hls::uint<group_bits, D>> fetch_group{this, "fetch_group"};
  hls::reg<bit> reading{this, "reading", 0_c};  // a group read is out; its words arrive now
  hls::reg<hls::uint<group_bits, D>> arriving_group{this, "arriving_group"};
  hls::reg<std::array<hls::uint<32, D>, bank_count * std::max(triangle_groups, record_groups)>> words{this, "words"};
  hls::reg<std::array<hls::uint<32, D>, bank_count * std::max(triangle_groups, record_groups)>> item{this, "item"};
  hls::reg<bit> assembled{this, "assembled", 0_c};  // `item` holds a whole item, not yet consumed
  hls::reg<triangle_id<C, D>> record_index{this, "record_index"};
  // Readout for the fill.
  hls::reg<hls::uint<C::y_bits + 1, D>> request_line{this, "request_line"};
  hls::reg<hls::uint<C::y_bits + 1, D>> stream_line{this, "stream_line"};
  // Counters.
  hls::reg<raster_status<C, D>> counters{this, "counters"};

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
    const auto& ctl = static_cast<const raster_control<C, D>&>(control);
    const auto& cnt = static_cast<const raster_status<C, D>&>(counters);
    const auto at = [&](int s) { return state == hls::uint<3, D>(s); };
    const bit running = !at(idle_state) & !at(done_state);
    raster_status<C, D> next = cnt;
    // Each child ticks once the inputs that flow forward to it are set, and before its
    // outputs are read; what flows back (the readies) is set after the child that reads it
    // has ticked, as a valid/ready handshake between siblings needs (the child takes its
    // inputs when this behaviour ends, and the cycle model's first pass runs it on the
    // inputs of the cycle before).

    // Start: latch the control registers, zero the counters, clear the span databases.
    hls::when((at(idle_state) | at(done_state)) & ctl.start, [&] {
      mode.next = ctl.mode;
      limit.next = ctl.triangles;
      entry_limit.next = ctl.entries;
      base.next = ctl.command_base;
      constants.next = ctl.constants;
      state.next = hls::uint<3, D>(clear_state);
      next = raster_status<C, D>{};
    });
    const bit clearing = at(clear_state);
    hls::when(clearing, [&] {
      fetch_index.next = 0_c;
      fetch_group.next = 0_c;
      record_index.next = 0_c;
      state.next = hls::select(mode, hls::uint<3, D>(load_records_state), hls::uint<3, D>(build_state));
    });

    // Command fetch: one group of four words (one from each bank) a cycle.
    const bit fetching = at(build_state) | at(load_records_state) | at(load_entries_state);
    const auto groups = hls::select(at(build_state), hls::uint<group_bits, D>(triangle_groups),
                                    hls::select(at(load_records_state), hls::uint<group_bits, D>(record_groups),
                                                hls::uint<group_bits, D>(1)));
    const auto items = hls::select(at(load_entries_state), entry_limit, hls::uint<16, D>(limit));
    // Records follow the triangles' space; entries follow the records.
    const auto region = hls::select(at(load_entries_state), hls::uint<19, D>(limit) * hls::constant<record_groups>{},
                                    hls::uint<19, D>(0_c));
    const auto item_offset = hls::wrap<hls::uint<19>>(fetch_index * groups);
    std::array<bank_request<D>, bank_count> requests;
    const bit item_waiting = assembled;
    bit consume = 0_c;
    const bit last_group = fetch_group == hls::wrap<hls::uint<group_bits>>(groups - 1_c);
    const bit can_issue = fetching & (fetch_index < items) & !(last_group & item_waiting & !consume);
    reading.next = 0_c;
    // (issue decided after consumption is known; see below)

    // The item in `words`: a triangle for setup, a shading record, or a span database entry.
    // `words` collects the groups of the item being read; `item` holds the last complete one
    // until its consumer takes it.
    const std::array<hls::uint<32, D>, bank_count * std::max(triangle_groups, record_groups)> w = words;
    const std::array<hls::uint<32, D>, bank_count * std::max(triangle_groups, record_groups)> complete = item;
    const auto triangle = unpack<input_triangle<C, D>>(complete);
    const auto record = unpack<shading_record<C, D>>(complete);
    const auto loaded = unpack<loaded_entry<C, D>>(complete);
    setup->in.valid = assembled & at(build_state);
    setup->in.data = triangle;
    setup.tick();
    consume = setup->in.fire();
    hls::when(at(load_records_state) & assembled, [&] { consume = 1_c; });

    // Setup to the walker and the triangle table.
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
    hls::when(at(load_records_state) & assembled, [&] {
      filler->table_write = 1_c;
      filler->table_data = record;
    });
    hls::when(record_out | (at(load_records_state) & assembled), [&] {
      record_index.next = hls::wrap<triangle_id<C, V>>(record_index + 1_c);
    });

    // Spans to the queue of their line's unit.
    const auto y = walker->out.data.y;
    const auto unit = hls::wrap<hls::uint<std::max(1, hls::clog2(N))>>(y);
    bit taken = 0_c;
    for (int u = 0; u < N; ++u) {
      auto& q = queues[static_cast<std::size_t>(u)];
      const bit mine = (N == 1) ? bit(1_c) : bit(unit == hls::uint<std::max(1, hls::clog2(N)), D>(u));
      q->push.valid = walker->out.valid & mine;
      q->push.data = walker->out.data;
      q.tick();
      hls::when(mine & q->push.ready, [&] { taken = 1_c; });
    }
    walker->out.ready = taken;

    // Queues to the insertion units; loaded entries (mode 1) straight to their unit.
    bit all_idle = 1_c, queues_empty = 1_c, load_taken = 0_c, dropped_now = 0_c;
    auto peak = hls::uint<8, D>(0_c);
    const auto load_unit = hls::wrap<hls::uint<std::max(1, hls::clog2(N))>>(loaded.y);
    // The readout's line requests go in with the spans (mode 0) or the loaded entries (mode 1).
    const bit filling = at(fill_state);
    const auto stream_unit = hls::wrap<hls::uint<std::max(1, hls::clog2(N))>>(stream_line);
    const auto request_unit = hls::wrap<hls::uint<std::max(1, hls::clog2(N))>>(request_line);
    const bit may_request = filling & (request_line < hls::constant<C::height>{}) &
                            (request_line < (stream_line + hls::constant<N>{}));
    bit requested = 0_c;
    for (int u = 0; u < N; ++u) {
      auto& ins = *inserters[static_cast<std::size_t>(u)];
      auto& q = queues[static_cast<std::size_t>(u)];
      ins.spans.valid = q->pop.valid;
      ins.spans.data = q->pop.data;
      ins.clear = clearing;
      const bit mine = (N == 1) ? bit(1_c) : bit(load_unit == hls::uint<std::max(1, hls::clog2(N)), D>(u));
      ins.load.valid = at(load_entries_state) & assembled & mine;
      ins.load.data = loaded;
      const bit requesting = (N == 1) ? bit(1_c) : bit(request_unit == hls::uint<std::max(1, hls::clog2(N)), D>(u));
      ins.request.valid = may_request & requesting;
      ins.request.data = hls::wrap<hls::uint<std::max(1, hls::clog2(C::height / N))>>(request_line >> hls::clog2(N));
      inserters[static_cast<std::size_t>(u)].tick();
      q->pop.ready = ins.spans.ready;
      hls::when(ins.load.valid & ins.load.ready, [&] { load_taken = 1_c; });
      hls::when(ins.request.valid & ins.request.ready, [&] { requested = 1_c; });
    }
    hls::when(load_taken, [&] { consume = 1_c; });

    // Issue the next group now that consumption is known.
    hls::when(can_issue & !(last_group & assembled & !consume), [&] {
      for (int b = 0; b < bank_count; ++b) {
        requests[b].addr = hls::wrap<hls::uint<19>>(base + region + item_offset + fetch_group);
        requests[b].read = 1_c;
      }
      reading.next = 1_c;
      arriving_group.next = fetch_group;
      hls::when(last_group, [&] {
        fetch_group.next = 0_c;
        fetch_index.next = hls::wrap<hls::uint<16>>(fetch_index + 1_c);
      }).otherwise([&] { fetch_group.next = hls::wrap<hls::uint<group_bits>>(fetch_group + 1_c); });
    });
    hls::when(consume, [&] { assembled.next = 0_c; });
    hls::when(reading, [&] {
      auto updated = w;
      for (int g = 0; g < std::max(triangle_groups, record_groups); ++g) {
        hls::when(arriving_group == hls::uint<group_bits, D>(g), [&] {
          for (int b = 0; b < bank_count; ++b) updated[static_cast<std::size_t>(g * bank_count + b)] = bank_rdata[b];
        });
      }
      words.next = updated;
      hls::when(arriving_group == hls::wrap<hls::uint<group_bits>>(groups - 1_c), [&] {
        item.next = updated;
        assembled.next = 1_c;
      });
    });

    // Readout: request lines in order from their units, stream their entries to the fill.
    fill_item<C, D> item;
    item.y = hls::wrap<line_y<C, V>>(stream_line);
    bit item_valid = 0_c, item_last = 0_c;
    for_each_inserter([&](int u, auto& ins) {
      const bit streaming = filling & ((N == 1) ? bit(1_c) : bit(stream_unit == hls::uint<std::max(1, hls::clog2(N)), D>(u)));
      hls::when(streaming, [&] {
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
    for_each_inserter([&](int u, auto& ins) {
      const bit streaming = filling & ((N == 1) ? bit(1_c) : bit(stream_unit == hls::uint<std::max(1, hls::clog2(N)), D>(u)));
      ins.entries.ready = streaming & filler->spans.ready;
    });
    const bit item_fire = item_valid & filler->spans.ready;
    hls::when(item_fire & item_last, [&] { stream_line.next = hls::wrap<hls::uint<C::y_bits + 1>>(stream_line + 1_c); });

    // Banks: the fetch reads all four; the fill reads texels from M0 and writes M1...
    hls::when(filling, [&] {
      requests[0] = filler->texture;
      for (int b = 0; b < frame_banks<C>; ++b) requests[static_cast<std::size_t>(b + 1)] = filler->frame[b];
    });
    bank = requests;

    // Phase changes.
    for_each_inserter([&](int, auto& ins) {
      all_idle = all_idle & ins.idle;
      hls::when(ins.dropped, [&] { dropped_now = 1_c; });
      hls::when(ins.peak > peak, [&] { peak = hls::wrap<hls::uint<8>>(ins.peak); });
    });
    for (auto& q : queues) queues_empty = queues_empty & q->empty;
    const bit fetched_all = (fetch_index >= items) & !reading & !assembled;
    hls::when(at(build_state) & fetched_all & (record_index == limit) & walker->idle & queues_empty & all_idle, [&] {
      state.next = hls::uint<3, D>(fill_state);
      request_line.next = 0_c;
      stream_line.next = 0_c;
    });
    hls::when(at(load_records_state) & fetched_all, [&] {
      state.next = hls::uint<3, D>(load_entries_state);
      fetch_index.next = 0_c;
      fetch_group.next = 0_c;
    });
    hls::when(at(load_entries_state) & fetched_all & all_idle, [&] {
      state.next = hls::uint<3, D>(fill_state);
      request_line.next = 0_c;
      stream_line.next = 0_c;
    });
    hls::when(filling & (stream_line == hls::constant<C::height>{}) & filler->idle, [&] {
      state.next = hls::uint<3, D>(done_state);
    });

    // Counters.
    auto count = [&](hls::uint<32, D>& c, const bit& when_true) {
      hls::when(when_true, [&] { c = hls::wrap<hls::uint<32>>(c + 1_c); });
    };
    auto stage = [&](stage_cycles<D>& s, const bit& busy, const bit& stalled) {
      count(s.busy, running & busy & !stalled);
      count(s.stalled, running & stalled);
      count(s.idle, running & !busy & !stalled);
    };
    hls::when(running, [&] { next.cycles = hls::wrap<hls::uint<32>>(next.cycles + 1_c); });
    count(next.build_cycles, fetching | clearing);
    count(next.fill_cycles, filling);
    count(next.triangles, setup->in.fire());
    count(next.spans, walker->out.valid & taken);
    count(next.spans_dropped, dropped_now);
    count(next.visible_spans, item_fire);
    next.pixels = filler->pixels;
    next.textured_pixels = filler->textured_pixels;
    hls::when(peak > next.db_peak, [&] { next.db_peak = peak; });
    stage(next.fetch, fetching & (fetch_index < items), item_waiting & !consume);
    stage(next.setup, !setup->in.ready | setup->out.valid, setup->out.valid & !setup->out.ready);
    stage(next.walk, !walker->idle, walker->out.valid & !taken);
    // The insertion units and the fill have no next stage that could stall them.
    stage(next.insert, !all_idle | !queues_empty, 0_c);
    stage(next.fill, filling & !filler->idle, 0_c);
    next.done = at(done_state);
    counters.next = next;
    status = next;
    status.done = at(done_state);
  }
};

}  // namespace tailor::raster
