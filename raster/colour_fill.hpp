// The colour fill: spans in, Gouraud-shaded, depth-tested, perspective-textured RGB pixels
// out to their banks, one pixel a cycle at the depth bank's limit (docs/banks.md).
//
// Stages, in order, every one of them in order of the pixels:
//   emit       a span's pixels a bank word at a time (a pair of 16-bit pixels, or one 32-bit
//              pixel), planes stepped from the span's first word; each pixel's fragment
//              (fragment_of: colour, s, t, q, depth); a word's pixels go to the depth unit
//              and, beside it, into a queue
//   depth      depth_unit (bank M2): read, compare, write back; the pass mask, in order
//   serialise  the pixels that passed, one a cycle
//   divide     perspective_divide (u = s/q, v = t/q), the same pipelined function as the
//              perspective divider block, carrying the pixel along
//   sample     texture_sampler (bank M1, through its texel cache) for textured pixels; the
//              pixel waits beside it in a queue, untextured ones too, to keep the order
//   write      MODULATE, the pixel format, one write a pixel (byte enables for its half of
//              a pair's word) to bank M3
// A frame starts with the colour clear: the background written to every word of M3 in
// raster order, one word a cycle, in the cycles the writes leave the bank free. A write to
// a word the clear has not reached waits for it (the clear runs ahead of the writes).
#pragma once

#include <string>

#include "hls/reg_fifo.hpp"
#include "raster/bank_request.hpp"
#include "raster/colour_divide_unit.hpp"
#include "raster/colour_walker.hpp"
#include "raster/depth_unit.hpp"
#include "raster/texture_sampler.hpp"

namespace tailor::raster {

using namespace hls::literals;

// The depth buffer and the sampler of a colour configuration: the depth format of its depth
// bits (16: two a word, 24: one), the sampler of its texel format.
template <class C>
using colour_depth_format = depth_format_of<C::spec.depth_bits>;
template <class C>
using colour_depth_buffer = depth_buffer<colour_depth_format<C>, colour_words<C>>;
template <class C, class D>
using colour_sampler = texture_sampler<colour_texel_format<C>, colour_texel_int_bits, colour_sample_frac, 9, 3, D>;

// The pixels of one bank word (a pair, or one) beside their depth test.
template <class C, class D>
struct colour_pair {
  hls::uint<colour_word_bits<C>, D> word;
  std::array<colour_fragment<C, D>, colour_group_pixels<C>> fragment;
  hls::uint<1, D> textured;
  texture_descriptor<D> texture;
  HLS_FIELDS(word, fragment, textured, texture)
};

// A shaded pixel on its way into the colour bank.
template <class C, class D>
struct colour_write {
  hls::uint<colour_word_bits<C>, D> word;
  hls::uint<1, D> half;
  pixel<typename C::pixel_format, D> px;
  hls::uint<1, D> textured;
  HLS_FIELDS(word, half, px, textured)
};

// Since the frame started.
template <class D>
struct colour_fill_counts {
  hls::uint<32, D> spans;            // spans taken
  hls::uint<32, D> fragments;        // pixels covered (depth-tested)
  hls::uint<32, D> written;          // pixels that passed and were written
  hls::uint<32, D> textured;         // of those, textured
  hls::uint<32, D> emit_busy;        // cycles a span was being emitted
  hls::uint<32, D> emit_stalled;     // of those, waiting for the depth unit
  hls::uint<32, D> long_span_cycles;     // cycles a span of 16 pixels or more was being emitted
  hls::uint<32, D> long_span_fragments;  // its pixels
  hls::uint<32, D> texel_waits;      // cycles the write waited for its texel
  hls::uint<32, D> clear_cycles;     // cycles of a full colour clear (after reset, a new background)
  hls::uint<32, D> resolve_cycles;   // cycles of the resolve at the frame's end
  hls::uint<32, D> resolve_writes;   // of those, background written to words the frame before wrote
  HLS_FIELDS(spans, fragments, written, textured, emit_busy, emit_stalled, long_span_cycles, long_span_fragments, texel_waits,
             clear_cycles, resolve_cycles, resolve_writes)
};

template <class C, class D>
struct colour_filler : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using P = typename C::pixel_format;
  using B = colour_depth_buffer<C>;
  // Pixels a bank word: the fill emits a word's pixels together, so the colour word and the
  // depth word must hold the same pixels.
  static constexpr int PW = colour_group_pixels<C>;
  static_assert((PW == 1 || PW == 2) && C::lanes == PW && B::format::pixels_per_word == PW,
                "colour_filler: a bank word of pixels a cycle, as many depths a depth word: 16-bit pixels (two a word) "
                "with 16-bit depth and 2 lanes, or 32-bit pixels (one a word) with 24-bit depth and 1 lane");
  static constexpr int group_shift = PW == 2 ? 1 : 0;  // x to its word in the line
  using word_index = uint<colour_word_bits<C>>;
  static constexpr int groups = C::width / PW;
  using group = uint<C::x_bits - group_shift>;

  hls::stream_in<colour_span<C, D>> spans{this, "span"};
  hls::in<bit> frame_start{this, "frame_start"};       // a pulse: a batch starts (see the three below)
  hls::in<bit> keep_colour{this, "keep_colour"};       // at frame_start: the frame goes on, no colour clear
  hls::in<bit> keep_depth{this, "keep_depth"};         // at frame_start: no new depth tag
  hls::in<bit> new_textures{this, "new_textures"};     // at frame_start: the texture bank changed, clear the texel cache
  hls::in<bit> last_span{this, "last_span"};           // no more spans this frame: resolve once drained
  hls::in<uint<32>> background{this, "background"};    // the background's bank word (both pixels)
  hls::in<uint<depth_func_bits>> depth_function{this, "depth_function"};
  hls::in<bit> depth_write{this, "depth_write"};
  hls::out<bank_request<D>> texture_bank{this, "texture_bank"};
  hls::in<uint<32>> texture_rdata{this, "texture_rdata"};
  hls::out<bank_request<D>> depth_bank{this, "depth_bank"};
  hls::in<uint<32>> depth_rdata{this, "depth_rdata"};
  hls::out<bank_request<D>> colour_bank{this, "colour_bank"};
  hls::out<bit> idle{this, "idle"};
  hls::out<colour_fill_counts<D>> counts{this, "counts"};
  hls::out<depth_counts<D>> depth_counts_out{this, "depth_counts"};
  hls::out<cache_counts<D>> cache_counts_out{this, "cache_counts"};

  hls::instance<depth_unit<B, D>> depth{this, "depth"};
  hls::instance<hls::reg_fifo<colour_pair<C, D>, 4, D>> beside_depth{this, "beside_depth", std::string("colour_pair_fifo_") + C::name};
  hls::instance<colour_sampler<C, D>> sampler{this, "sampler"};
  hls::instance<hls::reg_fifo<colour_pixel_job<C, D>, 8, D>> beside_texel{this, "beside_texel", std::string("colour_pixel_fifo_") + C::name};
  hls::instance<colour_divide_unit<C, D>> divider{this, "divider"};

  // Emit: the span being emitted and the one behind it.
  hls::reg<bit> pending{this, "pending", 0_c};
  hls::reg<colour_span<C, D>> next_span{this, "next_span"};
  hls::reg<bit> active{this, "active", 0_c};
  hls::reg<colour_span<C, D>> current{this, "current"};
  hls::reg<group> pair{this, "pair"};
  hls::reg<bit> long_span{this, "long_span", 0_c};  // the current span has 16 pixels or more
  hls::reg<attribute_values<C, D>> lane0{this, "lane0"};
  // Serialise: the lower pixel of the head pair has gone.
  hls::reg<bit> upper_next{this, "upper_next", 0_c};
  // A new depth frame (tag) asked for and not yet taken: the depth unit may be clearing.
  hls::reg<bit> depth_frame{this, "depth_frame", 0_c};
  // The colour clear: the words written this frame and the frame before, a bit each.
  static constexpr int map_words = (colour_words<C> + 31) / 32;
  using map_index = uint<hls::clog2(map_words)>;
  using map_count = uint<hls::clog2(map_words + 1)>;
  std::array<hls::ram<uint<32>, map_words>, 2> written{
      {{this, "written_map_0", hls::memory_kind::block_ram, hls::read_during_write::write_first},
       {this, "written_map_1", hls::memory_kind::block_ram, hls::read_during_write::write_first}}};
  hls::reg<bit> map_parity{this, "map_parity", 0_c};  // written_map_1 is this frame's
  hls::reg<bit> maps_valid{this, "maps_valid", 0_c};  // the maps describe the bank (not after reset)
  hls::reg<bit> drawing{this, "drawing", 0_c};
  hls::reg<bit> w2_valid{this, "w2_valid", 0_c};
  hls::reg<colour_write<C, D>> w2{this, "w2"};
  hls::reg<bit> resolving{this, "resolving", 0_c};
  hls::reg<bit> resolve_loaded{this, "resolve_loaded", 0_c};  // the maps' words at resolve_at arrive now
  hls::reg<map_index> resolve_at{this, "resolve_at"};
  hls::reg<map_count> resolve_next{this, "resolve_next"};
  hls::reg<uint<32>> dirty{this, "dirty"};
  hls::reg<bit> clearing{this, "clearing", 0_c};
  hls::reg<word_index> sweep{this, "sweep", 0_c};
  hls::reg<uint<32>> background_word{this, "background_word"};
  hls::reg<colour_fill_counts<D>> count{this, "count"};

  std::string module_name() const override { return std::string("colour_filler_") + C::name; }
  std::string source_header() const override { return "raster/colour_fill.hpp"; }
  std::string purpose() const override {
    return "colour span fill: Gouraud RGB, " + std::to_string(C::spec.depth_bits) +
           "-bit depth test, perspective-correct bilinear texture, " + P::name() + " writes";
  }
  std::string timing() const override {
    return std::string(PW == 2 ? "a pixel pair" : "a pixel") +
           " a cycle from a span (one every two cycles when its depth word is written), a written pixel a "
           "cycle; a pixel reaches its bank about " +
           std::to_string(6 + perspective_divider_stages + 4) +
           " cycles after its pair; the colour clear a word a cycle in free cycles of the colour bank";
  }

 protected:
  void behaviour() override {
    const bit starting = frame_start;
    auto c = static_cast<const colour_fill_counts<D>&>(count);

    // Emit. The span behind waits in next_span; it becomes current (planes at its first
    // pair) when the current one has emitted its last pair.
    const auto& cur = static_cast<const colour_span<C, D>&>(current);
    const auto x_of_group = [](const group& g) {
      if constexpr (PW == 2) {
        return hls::cat(g, uint<1>(0_c));
      } else {
        return g;
      }
    };
    const auto pair_x = hls::name(x_of_group(pair), "pair_x");
    colour_pair<C, D> out;
    out.word = hls::name(hls::wrap<word_index>(word_index(cur.y) * hls::constant<groups>{} + pair), "pair_word");
    out.textured = cur.look.shading.textured;
    out.texture = cur.look.shading.texture;
    depth_item<B, D> item;
    item.word = out.word;
    for (int l = 0; l < PW; ++l) {
      const hls::scope lane{"lane", l};
      const auto x = hls::name(pair_x + uint<1>(l), "x");
      item.covered[static_cast<std::size_t>(l)] = hls::name((x >= cur.x0) & (x <= cur.x1), "covered");
      const auto values = values_in_lane<C>(static_cast<const attribute_values<C, D>&>(lane0), cur.look.planes, l);
      out.fragment[static_cast<std::size_t>(l)] = fragment_of<C>(values);
      item.depth[static_cast<std::size_t>(l)] = out.fragment[static_cast<std::size_t>(l)].depth;
    }
    const bit last_pair = hls::name(static_cast<const group&>(pair) == hls::bits<C::x_bits - 1, group_shift>(cur.x1), "last_pair");
    depth->in.valid = active;
    depth->in.data = item;
    depth->func = depth_function;
    depth->write_enable = depth_write;
    depth->clear_depth = hls::uint<B::format::bits, D>(hls::constant<(1 << B::format::bits) - 1>{});
    depth->base = 0_c;
    const bit new_depth_frame = hls::name((starting & !keep_depth) | depth_frame, "new_depth_frame");
    depth->frame_valid = new_depth_frame;
    depth->bank_rdata = depth_rdata;
    depth.tick();
    depth_frame.next = new_depth_frame & !depth->frame_ready;
    // The queue beside the depth unit holds exactly the pairs in flight in it, at most its
    // queue_depth: it has room whenever the depth unit takes a pair.
    const bit emitted = hls::name(depth->in.fire(), "emitted");
    beside_depth->push.valid = emitted;
    beside_depth->push.data = out;
    beside_depth.tick();

    const auto plus_covered = [&](const auto& n) {
      if constexpr (PW == 2) {
        return hls::wrap<uint<32>>(n + item.covered[0] + item.covered[1]);
      } else {
        return hls::wrap<uint<32>>(n + item.covered[0]);
      }
    };
    hls::when(emitted, [&] {
      pair.next = hls::wrap<group>(pair + 1_c);
      lane0.next = values_step<C>(static_cast<const attribute_values<C, D>&>(lane0), cur.look.planes, PW);
      c.fragments = plus_covered(c.fragments);
      hls::when(long_span, [&] { c.long_span_fragments = plus_covered(c.long_span_fragments); });
    });
    hls::when(active & long_span, [&] { c.long_span_cycles = hls::wrap<uint<32>>(c.long_span_cycles + 1_c); });
    const bit finishing = hls::name(emitted & last_pair, "finishing");
    hls::when(finishing, [&] { active.next = 0_c; });
    const bit take = hls::name(pending & (!active | finishing), "take");
    const auto& queued = static_cast<const colour_span<C, D>&>(next_span);
    hls::when(take, [&] {
      current.next = queued;
      active.next = 1_c;
      const auto first = hls::name(hls::bits<C::x_bits - 1, group_shift>(queued.x0), "first_pair");
      pair.next = first;
      long_span.next = hls::name(queued.x1 - queued.x0 >= hls::constant<15>{}, "long");
      lane0.next = values_at_group<C>(queued.look.planes, x_of_group(first), queued.y, natural_product{});
    });
    spans.ready = !pending | take;
    hls::when(take, [&] { pending.next = 0_c; });
    hls::when(spans.fire(), [&] {
      next_span.next = spans.data;
      pending.next = 1_c;
      c.spans = hls::wrap<uint<32>>(c.spans + 1_c);
    });

    // Serialise the pixels that passed.
    const auto& result = depth->out.data;
    const auto& head_pair = beside_depth->pop.data;
    const bit have = depth->out.valid;
    const bit lower = hls::name(!upper_next & result.pass[0], "lower");
    // A word of one pixel has no upper one: its pixel goes as the lower.
    const bit upper = [&] {
      if constexpr (PW == 2) {
        return hls::name(result.pass[1], "upper");
      } else {
        return bit(0_c);
      }
    }();
    const bit emits = hls::name(have & (lower | upper), "emits");
    const bit chosen = hls::name(!lower, "chosen_half");  // 0: the lower pixel
    undivided_pixel<C, D> passed;
    auto fragment = head_pair.fragment[0];
    if constexpr (PW == 2) hls::when(chosen, [&] { fragment = head_pair.fragment[1]; });
    passed.job.word = head_pair.word;
    passed.job.half = chosen;
    passed.job.colour = fragment.colour;
    passed.job.textured = head_pair.textured;
    passed.s = fragment.s;
    passed.t = fragment.t;
    passed.q = fragment.q;
    passed.texture = head_pair.texture;

    // Divide every pixel (the untextured ones keep their place in the order).
    divider->in.valid = emits;
    divider->in.data = passed;
    divider.tick();
    const bit pixel_taken = hls::name(emits & divider->in.ready, "pixel_taken");
    // The pair is done when its last passing pixel goes (at once when none passed).
    const bit pair_done = hls::name(have & (!emits | (pixel_taken & !(lower & upper))), "pair_done");
    depth->out.ready = pair_done;
    beside_depth->pop.ready = pair_done;
    hls::when(pixel_taken & lower & upper, [&] { upper_next.next = 1_c; });
    hls::when(pair_done, [&] { upper_next.next = 0_c; });

    // Sample the textured ones; every pixel waits beside the sampler.
    const auto& divided = divider->out;
    const bit needs_texel = hls::name(divided.data.job.textured, "needs_texel");
    // The queue ticks before its push_ready is read (its push is set below, flowing back).
    beside_texel.tick();
    sampler->sample.valid = divided.valid & needs_texel & beside_texel->push.ready;
    sampler->sample.data = texture_request(divided.data.uv, divided.data.texture);
    sampler->invalidate = starting & new_textures;  // every stage is idle at a start
    sampler->bank_rdata = texture_rdata;
    sampler.tick();
    const bit pass_on = hls::name(beside_texel->push.ready & (!needs_texel | sampler->sample.ready), "pass_on");
    divider->out.ready = pass_on;
    beside_texel->push.valid = divided.valid & pass_on;
    beside_texel->push.data = divided.data.job;

    // Write, stage 1: the head pixel, with its texel, shaded; its word's bit of the frame's
    // written map read. Stage 2: the first write of a word this frame writes all of it (the
    // other pixel background), a later one its half; the map remembers the word.
    const auto& w = beside_texel->pop.data;
    const bit texel_here = hls::name(!w.textured | sampler->texel.valid, "texel_here");
    const bit pops = hls::name(beside_texel->pop.valid & texel_here & !clearing & !resolving, "pops");
    beside_texel->pop.ready = pops;
    sampler->texel.ready = pops & w.textured;
    auto shaded = w.colour;
    hls::when(w.textured, [&] { shaded = modulate(w.colour, sampler->texel.data); });
    colour_write<C, D> staged;
    staged.word = w.word;
    staged.half = w.half;
    staged.px = colour_pixel<C>(shaded);
    staged.textured = w.textured;
    const auto map_of = [](const auto& word) { return hls::name(hls::bits<colour_word_bits<C> - 1, 5>(word), "map_word"); };
    w2_valid.next = pops;
    hls::when(pops, [&] {
      w2.next = staged;
      for (auto& m : written) m.read(map_of(w.word));
    });

    const auto& w2_job = static_cast<const colour_write<C, D>&>(w2);
    const auto this_map = hls::name(hls::select(map_parity, written[1].q(), written[0].q()), "this_map");
    const auto last_map = hls::name(hls::select(map_parity, written[0].q(), written[1].q()), "last_map");
    const auto bit_of_word = hls::name(uint<32>(1_c) << hls::bits<4, 0>(w2_job.word), "bit_of_word");
    const bit seen = hls::name((this_map & bit_of_word) != 0_c, "seen");
    auto both = [&] {
      if constexpr (PW == 2) {
        return word_pixels<P, D>{w2_job.px, w2_job.px};
      } else {
        return word_pixels<P, D>{w2_job.px};
      }
    }();
    if constexpr (PW == 2) {
      const auto background_px = unpack_word<P>(static_cast<const uint<32>&>(background_word))[0];
      hls::when(!seen & w2_job.half, [&] { both[0] = background_px; });
      hls::when(!seen & !w2_job.half, [&] { both[1] = background_px; });
    }
    const auto write_map = [&](const auto& index, const auto& value) {
      hls::when(map_parity, [&] { written[1].write(index, value); }).otherwise([&] { written[0].write(index, value); });
    };
    const auto write_last_map = [&](const auto& index, const auto& value) {
      hls::when(map_parity, [&] { written[0].write(index, value); }).otherwise([&] { written[1].write(index, value); });
    };

    // The resolve, once the frame's last pixel is written: the words written in the frame
    // before and not in this one get the background (the others have it already), and the
    // frame before's map is zeroed to be the next frame's.
    const bit resolve_loaded_now = resolve_loaded;
    auto dirty_now = hls::name(hls::select(resolve_loaded_now, hls::wrap<uint<32>>(last_map & ~this_map), static_cast<const uint<32>&>(dirty)), "dirty_now");
    map_index lowest = 0_c;
    for (int k = 31; k >= 0; --k) hls::when(hls::bit<0>(dirty_now >> k) == 1_c, [&] { lowest = map_index(k); });
    const bit has_dirty = hls::name(dirty_now != 0_c, "has_dirty");
    const auto dirty_after = hls::name(hls::wrap<uint<32>>(dirty_now & hls::wrap<uint<32>>(dirty_now - 1_c)), "dirty_after");
    const bit next_read = hls::name(resolving & (dirty_after == 0_c) & (resolve_next < hls::constant<map_words>{}), "next_read");

    bank_request<D> write;
    hls::when(w2_valid, [&] {
      write.addr = hls::wrap<uint<bank_address_bits>>(w2_job.word);
      write.wdata = pack_word<P>(both);
      if constexpr (PW == 2) {
        write.byte_enable = hls::select(seen, hls::select(w2_job.half, uint<4>(0b1100_c), uint<4>(0b0011_c)), uint<4>(15_c));
      } else {
        write.byte_enable = 15_c;  // a word is its pixel
      }
      write.write = 1_c;
      write_map(hls::bits<colour_word_bits<C> - 1, 5>(w2_job.word), this_map | bit_of_word);
      c.written = hls::wrap<uint<32>>(c.written + 1_c);
    }).elsewhen(clearing, [&] {
      // The full clear (after reset, or a new background): every word, and both maps zeroed.
      write.addr = hls::wrap<uint<bank_address_bits>>(sweep);
      write.wdata = background_word;
      write.byte_enable = 15_c;
      write.write = 1_c;
      hls::when(hls::bits<4, 0>(sweep) == 0_c, [&] {
        for (auto& m : written) m.write(map_of(sweep), uint<32>(0_c));
      });
      sweep.next = hls::wrap<word_index>(sweep + 1_c);
      c.clear_cycles = hls::wrap<uint<32>>(c.clear_cycles + 1_c);
      hls::when(sweep == hls::constant<colour_words<C> - 1>{}, [&] { clearing.next = 0_c; });
    }).elsewhen(resolving, [&] {
      hls::when(has_dirty, [&] {
        write.addr = hls::wrap<uint<bank_address_bits>>(hls::cat(static_cast<const map_index&>(resolve_at), hls::wrap<uint<5>>(lowest)));
        write.wdata = background_word;
        write.byte_enable = 15_c;
        write.write = 1_c;
        c.resolve_writes = hls::wrap<uint<32>>(c.resolve_writes + 1_c);
      });
      hls::when(resolve_loaded_now, [&] { write_last_map(resolve_at, uint<32>(0_c)); });
      c.resolve_cycles = hls::wrap<uint<32>>(c.resolve_cycles + 1_c);
      resolve_loaded.next = next_read;
      dirty.next = dirty_after;
      hls::when(next_read, [&] {
        for (auto& m : written) m.read(hls::wrap<map_index>(resolve_next));
        resolve_at.next = hls::wrap<map_index>(resolve_next);
        resolve_next.next = hls::wrap<map_count>(resolve_next + 1_c);
      });
      hls::when((dirty_after == 0_c) & (resolve_next == hls::constant<map_words>{}), [&] {
        resolving.next = 0_c;
        map_parity.next = !map_parity;
      });
    });
    hls::when(w2_valid, [&] { c.textured = hls::wrap<uint<32>>(c.textured + w2_job.textured); });
    colour_bank = write;

    // The frame's last span has gone and every stage has drained: resolve.
    const bit drained = hls::name(drawing & last_span & !depth_frame & !pending & !active & !depth->out.valid & depth->frame_ready &
                                      beside_depth->empty & divider->idle & beside_texel->empty & sampler->idle & !w2_valid &
                                      !clearing,
                                  "drained");
    hls::when(drained, [&] {
      drawing.next = 0_c;
      resolving.next = 1_c;
      resolve_loaded.next = 0_c;
      resolve_next.next = 0_c;
      dirty.next = 0_c;
    });
    hls::when(beside_texel->pop.valid & !texel_here, [&] { c.texel_waits = hls::wrap<uint<32>>(c.texel_waits + 1_c); });
    hls::when(active, [&] { c.emit_busy = hls::wrap<uint<32>>(c.emit_busy + 1_c); });
    hls::when(active & !emitted, [&] { c.emit_stalled = hls::wrap<uint<32>>(c.emit_stalled + 1_c); });
    texture_bank = sampler->bank;
    depth_bank = depth->bank;

    hls::when(starting & !keep_colour, [&] {
      // A full clear when the maps do not describe the bank (after reset) or the background
      // changed; otherwise the resolve of the frame before has left the background in place.
      hls::when(!maps_valid | (background != background_word), [&] {
        clearing.next = 1_c;
        sweep.next = 0_c;
        maps_valid.next = 1_c;
      });
      background_word.next = background;
    });
    // A batch that keeps the frame: the resolve of the batch before swapped the maps and
    // zeroed the older one; swapped back, the frame's map goes on (so a word it wrote keeps
    // its other pixel) and the older one, zero, makes this batch's resolve write nothing.
    hls::when(starting & keep_colour, [&] { map_parity.next = !map_parity; });
    hls::when(starting, [&] {
      drawing.next = 1_c;
      c.spans = 0_c;
      c.fragments = 0_c;
      c.written = 0_c;
      c.textured = 0_c;
      c.emit_busy = 0_c;
      c.emit_stalled = 0_c;
      c.long_span_cycles = 0_c;
      c.long_span_fragments = 0_c;
      c.texel_waits = 0_c;
      c.clear_cycles = 0_c;
      c.resolve_cycles = 0_c;
      c.resolve_writes = 0_c;
    });
    count.next = hls::name_fields(c);
    counts = count;
    depth_counts_out = depth->counts;
    cache_counts_out = sampler->counts;
    idle = hls::name(!drawing & !resolving & !clearing & !depth_frame, "idle");
  }

};

}  // namespace tailor::raster
