// The colour rasteriser (the geometric-visualisation pipeline): triangle fetch from the
// command bank, parallel setup, the span walk and the colour fill (depth test, perspective
// texture, RGB writes), each stream in a bank of its own (docs/banks.md): commands M0,
// textures M1, depth M2, colour M3. Setup overlaps the fill: nothing waits for a phase.
// Every stage counts its busy, stalled and idle cycles (pipeline statistics per frame).
#pragma once

#include <array>
#include <string>

#include "raster/colour_fill.hpp"
#include "raster/counters.hpp"
#include "raster/setup_units.hpp"
#include "raster/triangle_fetch.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct colour_control {
  hls::uint<1, D> start;
  hls::uint<C::triangle_bits, D> triangles;
  hls::uint<19, D> command_base;  // the triangle list's first word in the command bank
  hls::uint<32, D> background;    // the background's colour word (both pixels)
  hls::uint<depth_func_bits, D> depth_function;
  hls::uint<1, D> depth_write;
  // A batch of a frame drawn already: keep its colour (no clear; its written-word map goes on),
  // keep its depth (no new depth frame); and the texture bank changed since the last start
  // (the texel cache is cleared first). All 0: a new frame, as after reset.
  hls::uint<1, D> keep_colour, keep_depth, new_textures;
  HLS_FIELDS(start, triangles, command_base, background, depth_function, depth_write, keep_colour, keep_depth, new_textures)
};

template <class C, class D>
struct colour_status {
  hls::uint<1, D> done;
  hls::uint<32, D> cycles;      // from start to done
  hls::uint<32, D> triangles;   // taken by setup
  hls::uint<32, D> records;     // set up with a line on screen
  stage_cycles<D> fetch, setup, walk, fill;  // fill: the span emitter
  colour_fill_counts<D> pixels;
  depth_counts<D> depth;
  cache_counts<D> texels;
  HLS_FIELDS(done, cycles, triangles, records, fetch, setup, walk, fill, pixels, depth, texels)
};

template <class C, class D>
struct colour_top;

// colour_top of a configuration as a template of the domain alone, for hls::trace and the
// co-simulation harness: one holder, so that no translation unit needs an alias of its own.
template <class C>
struct colour_top_of {
  template <class D>
  using type = colour_top<C, D>;
};

template <class C, class D>
struct colour_top : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  HLS_STATES(top_phase, idle, run, done);
  static_assert(C::spec.banks.commands == 0 && C::spec.banks.texture == 1 && C::spec.banks.depth == 2 && C::spec.banks.frame == 3,
                "colour_top: commands in M0, textures in M1, depth in M2, colour in M3");

  hls::in<colour_control<C, D>> control{this, "control"};
  hls::out<colour_status<C, D>> status{this, "status"};
  hls::out<std::array<bank_request<D>, bank_count>> bank{this, "bank"};
  hls::in<std::array<uint<32>, bank_count>> bank_rdata{this, "bank_rdata"};

  hls::instance<triangle_fetch<C, D>> fetch{this, "fetch"};
  hls::instance<setup_parallel<C, D>> setup{this, "setup"};
  hls::instance<colour_walker<C, D>> walker{this, "walker"};
  hls::instance<colour_filler<C, D>> filler{this, "filler"};

  hls::reg<uint<2>> state{this, "state", top_phase::idle};
  hls::reg<colour_control<C, D>> latched{this, "latched"};
  hls::reg<bit> frame_start{this, "frame_start", 0_c};  // the cycle after start: the fill's frame begins
  hls::reg<triangle_id<C, D>> records_out{this, "records_out"};
  hls::reg<colour_status<C, D>> counts{this, "counts"};
  hls::reg<cache_counts<D>> texels_at_start{this, "texels_at_start"};  // the sampler counts from reset

  std::string module_name() const override { return std::string("colour_raster_") + C::name; }
  std::string source_header() const override { return "raster/colour_top.hpp"; }
  std::string purpose() const override {
    return std::string("colour rasteriser, ") + C::name +
           " configuration: triangle fetch, parallel setup, span walk, depth-tested perspective-textured RGB fill";
  }
  std::string timing() const override { return "a frame from control_start to status_done; see status_cycles"; }

 protected:
  void behaviour() override {
    const auto& ctl = static_cast<const colour_control<C, D>&>(control);
    const auto& k = static_cast<const colour_control<C, D>&>(latched);
    const bit running = hls::name(state == top_phase::run, "running");
    const bit starting = hls::name(((state == top_phase::idle) | (state == top_phase::done)) & ctl.start, "starting");
    hls::when(starting, [&] {
      latched.next = ctl;
      state.next = uint<2>(top_phase::run);
      records_out.next = 0_c;
    });
    frame_start.next = starting;

    fetch->clear = starting;
    fetch->triangles = k.triangles;
    fetch->base = k.command_base;
    using layout = triangle_layout<C>;
    std::array<uint<32>, layout::bank_count> fetched_words;
    for (int b = 0; b < layout::bank_count; ++b) fetched_words[static_cast<std::size_t>(b)] = bank_rdata[layout::banks[static_cast<std::size_t>(b)]];
    fetch->bank_rdata = fetched_words;
    fetch.tick();

    setup->in.valid = fetch->item.valid & running;
    setup->in.data = unpack<input_triangle<C, D>>(static_cast<const typename triangle_fetch<C, D>::item_words&>(fetch->item.data));
    setup.tick();
    fetch->item.ready = setup->in.ready & running;

    walker->in.valid = setup->out.valid;
    walker->in.data = setup->out.data;
    walker.tick();
    setup->out.ready = walker->in.ready;
    const bit record_out = hls::name(setup->out.valid & walker->in.ready, "record_out");
    hls::when(record_out, [&] { records_out.next = hls::wrap<triangle_id<C, hls::value_domain>>(records_out + 1_c); });

    // Every triangle fetched, set up and walked: no span follows.
    const bit all_spans = hls::name(running & !frame_start & fetch->done & (records_out == k.triangles) & walker->idle, "all_spans");
    filler->last_span = all_spans;
    filler->spans.valid = walker->out.valid;
    filler->spans.data = walker->out.data;
    filler->frame_start = frame_start;
    filler->keep_colour = k.keep_colour;
    filler->keep_depth = k.keep_depth;
    filler->new_textures = k.new_textures;
    filler->background = k.background;
    filler->depth_function = k.depth_function;
    filler->depth_write = k.depth_write;
    filler->texture_rdata = bank_rdata[C::spec.banks.texture];
    filler->depth_rdata = bank_rdata[C::spec.banks.depth];
    filler.tick();
    walker->out.ready = filler->spans.ready;

    // Banks: the fill first; the triangle list in the cycles it leaves the banks.
    std::array<bank_request<D>, bank_count> fill_requests;
    fill_requests[C::spec.banks.texture] = filler->texture_bank;
    fill_requests[C::spec.banks.depth] = filler->depth_bank;
    fill_requests[C::spec.banks.frame] = filler->colour_bank;
    std::array<bit, layout::bank_count> free;
    for (int b = 0; b < layout::bank_count; ++b) {
      const auto& r = fill_requests[static_cast<std::size_t>(layout::banks[static_cast<std::size_t>(b)])];
      free[static_cast<std::size_t>(b)] = !(r.read | r.write);
    }
    fetch->bank_free = free;
    auto requests = fill_requests;
    for (int b = 0; b < layout::bank_count; ++b) {
      const auto bank_index = static_cast<std::size_t>(layout::banks[static_cast<std::size_t>(b)]);
      hls::when(fetch->bank[b].read, [&] { requests[bank_index] = fetch->bank[b]; });
    }
    bank = requests;

    // Done: every triangle fetched, set up and walked, and the fill drained (its colour
    // clear and the depth unit's frame start included).
    const bit finished = hls::name(all_spans & filler->idle, "finished");
    hls::when(finished, [&] { state.next = uint<2>(top_phase::done); });

    count(starting, running, record_out);
  }

 private:
  static void stage(stage_cycles<D>& s, const bit& running, const bit& busy, const bit& stalled) {
    hls::when(running & busy & !stalled, [&] { s.busy = hls::wrap<uint<32>>(s.busy + 1_c); });
    hls::when(running & stalled, [&] { s.stalled = hls::wrap<uint<32>>(s.stalled + 1_c); });
    hls::when(running & !busy & !stalled, [&] { s.idle = hls::wrap<uint<32>>(s.idle + 1_c); });
  }

  // Pipeline statistics: each stage busy (working), stalled (its output waits on the next
  // stage) or idle, in every cycle of the frame.
  void count(const bit& starting, const bit& running, const bit& record_out) {
    colour_status<C, D> s = counts;
    hls::when(starting, [&] { s = colour_status<C, D>{}; });
    hls::when(running, [&] { s.cycles = hls::wrap<uint<32>>(s.cycles + 1_c); });
    hls::when(setup->in.fire(), [&] { s.triangles = hls::wrap<uint<32>>(s.triangles + 1_c); });
    hls::when(record_out & setup->out.data.valid, [&] { s.records = hls::wrap<uint<32>>(s.records + 1_c); });
    stage(s.fetch, running, fetch->busy | fetch->item.valid, fetch->item.valid & !fetch->item.ready);
    stage(s.setup, running, !setup->in.ready | setup->out.valid, setup->out.valid & !setup->out.ready);
    stage(s.walk, running, !walker->idle, walker->out.valid & !walker->out.ready);
    const auto& fill = filler->counts;
    stage(s.fill, running, !filler->idle, 0_c);
    s.pixels = fill;
    s.depth = filler->depth_counts_out;
    // The texel cache counts since reset; the frame's are the difference.
    const auto& texels = static_cast<const cache_counts<D>&>(filler->cache_counts_out);
    const auto& base = static_cast<const cache_counts<D>&>(texels_at_start);
    s.texels.hits = hls::wrap<uint<32>>(texels.hits - base.hits);
    s.texels.misses = hls::wrap<uint<32>>(texels.misses - base.misses);
    s.texels.refills = hls::wrap<uint<32>>(texels.refills - base.refills);
    s.texels.stall_cycles = hls::wrap<uint<32>>(texels.stall_cycles - base.stall_cycles);
    hls::when(starting, [&] { texels_at_start.next = texels; });
    counts.next = hls::name_fields(s);
    // The counts as they were when the frame finished; done is the phase itself, so that a
    // new start clears it at once.
    colour_status<C, D> out = counts;
    out.done = state == top_phase::done;
    status = out;
  }
};

}  // namespace tailor::raster
