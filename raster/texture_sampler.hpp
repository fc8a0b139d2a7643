// The texture sampler: a sample (u, v, texture) in, its filtered RGBA8 texel out, through a
// texel cache in block RAM in front of the texture bank; one sample a cycle while it hits.
//
// Cache. Four quadrants, one per (x parity, y parity) of a texel, so that the four texels of a
// bilinear footprint (columns x, x + 1 and rows y, y + 1) are in four different quadrants and
// are read in one cycle. Each quadrant is direct-mapped with its own tags: 2^Log2Sets sets of
// one half line, the texels of its parity among a line of 2^Log2Line texels of one row. A
// line's set is its number in the quadrant's rows, row-major ((y / 2) * lines a row + x / line,
// low bits), so that neighbouring lines and rows are in different sets; its tag is the bank
// word of its first texel, so that textures share the cache without flushing. A miss stalls:
// the line of the first quadrant that misses is read from the bank, one word a cycle, into the
// two quadrants of its row (a word of RGB555 holds an even and an odd texel), and the sample
// is looked up again; a footprint misses at most four lines and each refill keeps the others.
//
// Pipeline: the lookup (tags and texels read), then the check (tags compared; the texels are
// the RAMs' outputs), then the filter's two stages. `invalidate` clears every tag (2^Log2Sets
// cycles, also after reset); raise it while `idle`, after the bank's textures changed (at any
// other moment it only costs the clear: a held sample is looked up again).
#pragma once

#include <string>

#include "raster/bank_request.hpp"
#include "raster/texel_filter.hpp"

namespace tailor::raster {

using namespace hls::literals;

// One quadrant's part of a sample: whether it needs a texel, and where that texel is.
template <int Log2Sets, int SlotBits, class D>
struct quadrant_lookup {
  hls::uint<1, D> needed;
  hls::uint<texture_word_bits, D> tag;  // the bank word of the line's first texel
  hls::uint<1, D> odd_first;            // that texel is the word's upper half (1-texel-wide RGB555)
  hls::uint<Log2Sets, D> set;
  hls::uint<SlotBits, D> slot;          // the texel's address in the quadrant's RAM
  HLS_FIELDS(needed, tag, odd_first, set, slot)
};

template <int F, int Log2Sets, int SlotBits, class D>
struct cache_lookup {
  std::array<quadrant_lookup<Log2Sets, SlotBits, D>, 4> quadrant;
  std::array<hls::uint<2, D>, 4> source;  // the quadrant of each texel of the footprint (00, 10, 01, 11)
  hls::uint<F, D> fx, fy;
  std::array<hls::uint<1, D>, 4> border;  // the footprint's texels that are the border colour's
  HLS_FIELDS(quadrant, source, fx, fy, border)
};

template <class D>
struct cache_counts {
  hls::uint<32, D> hits;          // samples that found their texels at the first look
  hls::uint<32, D> misses;        // samples that did not
  hls::uint<32, D> refills;       // lines read from the bank
  hls::uint<32, D> stall_cycles;  // cycles a sample waited for a refill (and its second look)
  HLS_FIELDS(hits, misses, refills, stall_cycles)
};

}  // namespace tailor::raster

namespace hls {
template <int Log2Sets, int SlotBits, class D0, class D>
struct rebind<tailor::raster::quadrant_lookup<Log2Sets, SlotBits, D0>, D> {
  using type = tailor::raster::quadrant_lookup<Log2Sets, SlotBits, D>;
};
template <int F, int Log2Sets, int SlotBits, class D0, class D>
struct rebind<tailor::raster::cache_lookup<F, Log2Sets, SlotBits, D0>, D> {
  using type = tailor::raster::cache_lookup<F, Log2Sets, SlotBits, D>;
};
}  // namespace hls

namespace tailor::raster {

template <texel_format Fmt, int I, int F, int Log2Sets, int Log2Line, class D>
struct texture_sampler : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  static_assert(Log2Sets >= 1 && Log2Line >= 1 && Log2Line <= max_log2_side,
                "texture sampler: at least two sets and a line of 2 to 1024 texels");
  HLS_STATES(cache_phase, clearing, running, refilling, replaying);

  static constexpr int line = 1 << Log2Line;
  static constexpr int sets = 1 << Log2Sets;
  static constexpr int line_words = Fmt == texel_format::rgb555 ? line / 2 : line;
  static constexpr int slot_bits = Log2Sets + Log2Line - 1;
  static constexpr int count_bits = hls::clog2(line_words + 1);
  static constexpr int filter_stages = 2;
  using request = sample_request<I, F, D>;
  using lookup_type = cache_lookup<F, Log2Sets, slot_bits, D>;
  using quadrant_type = quadrant_lookup<Log2Sets, slot_bits, D>;
  using set_index = uint<Log2Sets>;
  using stored_texel = uint<texel_bits<Fmt>>;
  using tag_word = uint<texture_word_bits + 1>;  // valid in the top bit

  hls::stream_in<request> sample{this, "sample"};
  hls::stream_out<rgba8<D>> texel{this, "texel"};
  hls::in<bit> invalidate{this, "invalidate"};
  hls::out<bank_request<D>> bank{this, "bank"};
  hls::in<uint<32>> bank_rdata{this, "bank_rdata"};  // the word read the cycle before
  hls::out<bit> idle{this, "idle"};
  hls::out<cache_counts<D>> counts{this, "counts"};

  std::array<hls::ram<tag_word, sets>, 4> tags{{{this, "tags_0", hls::memory_kind::block_ram, hls::read_during_write::undefined},
                                                {this, "tags_1", hls::memory_kind::block_ram, hls::read_during_write::undefined},
                                                {this, "tags_2", hls::memory_kind::block_ram, hls::read_during_write::undefined},
                                                {this, "tags_3", hls::memory_kind::block_ram, hls::read_during_write::undefined}}};
  // Write-first: the second look after a refill reads in the cycle of its last write.
  std::array<hls::ram<stored_texel, sets * line / 2>, 4> texels{
      {{this, "texels_0", hls::memory_kind::block_ram, hls::read_during_write::write_first},
       {this, "texels_1", hls::memory_kind::block_ram, hls::read_during_write::write_first},
       {this, "texels_2", hls::memory_kind::block_ram, hls::read_during_write::write_first},
       {this, "texels_3", hls::memory_kind::block_ram, hls::read_during_write::write_first}}};
  hls::reg<uint<2>> phase{this, "phase", cache_phase::clearing};
  hls::reg<set_index> sweep{this, "sweep", 0_c};
  hls::reg<bit> held_valid{this, "held_valid", 0_c};  // a sample in the check stage
  hls::reg<lookup_type> held{this, "held"};
  hls::reg<bit> retried{this, "retried", 0_c};  // the held sample has been looked up again
  hls::reg<uint<texture_word_bits>> refill_tag{this, "refill_tag", 0_c};
  hls::reg<set_index> refill_set{this, "refill_set", 0_c};
  hls::reg<bit> refill_row{this, "refill_row", 0_c};  // the quadrants' y parity
  hls::reg<bit> refill_odd{this, "refill_odd", 0_c};
  hls::reg<uint<count_bits>> requested{this, "requested", 0_c};
  hls::reg<bit> arriving{this, "arriving", 0_c};
  hls::reg<uint<count_bits>> arrival{this, "arrival", 0_c};
  hls::reg<cache_counts<D>> count{this, "count"};
  hls::pipeline<D> filter{this, "filter", filter_stages};

  std::string module_name() const override {
    return std::string("texture_sampler_") + format_name(Fmt) + "_s" + std::to_string(sets) + "_l" + std::to_string(line);
  }
  std::string source_header() const override { return "raster/texture_sampler.hpp"; }
  std::string purpose() const override {
    return std::string("nearest and bilinear texture sampling (") + format_name(Fmt) + ", S" + std::to_string(I) + "." +
           std::to_string(F) + " texel coordinates) through a 4-quadrant direct-mapped texel cache, " +
           std::to_string(sets) + " lines of " + std::to_string(line) + " texels a row parity";
  }
  std::string timing() const override {
    return "one sample a cycle on hits, its texel " + std::to_string(2 + filter_stages) +
           " cycles after it is taken; a line miss costs " + std::to_string(line_words + 2) +
           " cycles (the check that finds it, a bank word a cycle, bank_rdata the cycle after the read, the second look with the last word); " + std::to_string(sets) +
           " cycles to clear after reset and invalidate";
  }

  // Where the texels of a sample are in the cache.
  static lookup_type lookup(const request& s) {
    const auto p = hls::name_fields(footprint_of(s));
    const auto& t = s.texture;
    const auto log2_width = side_log2(t.log2_width);
    const auto row_shift = hls::name(hls::select(log2_width > hls::constant<Log2Line>{},
                                                 hls::wrap<uint<4>>(log2_width - hls::constant<Log2Line>{}), uint<4>(0)),
                                     "row_shift");
    const std::array<texel_index<D>, 2> xs{p.x.i0, p.x.i1}, ys{p.y.i0, p.y.i1};
    lookup_type l;
    for (int q = 0; q < 4; ++q) {
      const hls::scope quadrant{"quadrant", q};
      const bit x0_here = hls::bit<0>(xs[0]) == uint<1>(q & 1), x1_here = hls::bit<0>(xs[1]) == uint<1>(q & 1);
      const bit y0_here = hls::bit<0>(ys[0]) == uint<1>(q >> 1), y1_here = hls::bit<0>(ys[1]) == uint<1>(q >> 1);
      const auto x = hls::name(hls::select(x0_here, xs[0], xs[1]), "x");
      const auto y = hls::name(hls::select(y0_here, ys[0], ys[1]), "y");
      const auto first = hls::name(texel_number(t, x & texel_index<D>((1 << max_log2_side) - line), y), "line_first");
      auto& a = l.quadrant[q];
      a.needed = (x0_here | x1_here) & (y0_here | y1_here);
      a.tag = location_of<Fmt>(t, first).word;
      a.odd_first = hls::bit<0>(first);
      a.set = (hls::wrap<set_index>(y >> 1) << row_shift) | hls::wrap<set_index>(x >> Log2Line);
      if constexpr (Log2Line > 1) a.slot = hls::cat(a.set, hls::bits<Log2Line - 1, 1>(x));
      else a.slot = a.set;
    }
    for (int k = 0; k < 4; ++k) l.source[k] = hls::cat(hls::bit<0>(ys[k >> 1]), hls::bit<0>(xs[k & 1]));
    l.fx = p.x.frac;
    l.fy = p.y.frac;
    l.border = border_texels(p);
    return hls::name_fields(l);
  }

 protected:
  void behaviour() override {
    const auto& h = static_cast<const lookup_type&>(held);
    const auto& c = static_cast<const cache_counts<D>&>(count);
    const bit running = hls::name(phase == cache_phase::running, "running");
    const bit refilling = hls::name(phase == cache_phase::refilling, "refilling");
    const bit replaying = hls::name(phase == cache_phase::replaying, "replaying");
    const bit clearing = hls::name(phase == cache_phase::clearing, "clearing");

    // Check: the held sample's tags against its lines.
    std::array<bit, 4> miss;
    for (int q = 0; q < 4; ++q) {
      const hls::scope quadrant{"quadrant", q};
      const auto stored = tags[q].q();
      const bit present = hls::bit<texture_word_bits>(stored) & (hls::bits<texture_word_bits - 1, 0>(stored) == h.quadrant[q].tag);
      miss[q] = hls::name(h.quadrant[q].needed & !present, "miss");
    }
    const bit hit = hls::name(!(miss[0] | miss[1] | miss[2] | miss[3]), "hit");
    const bit missed = hls::name(running & held_valid & !hit & !invalidate, "missed");

    // Filter: the four texels, from the RAMs' outputs, blended in two stages.
    auto filtered = filter.run(running & held_valid & hit, texel.ready, [&](auto& p) {
      const std::array<stored_texel, 4> read{texels[0].q(), texels[1].q(), texels[2].q(), texels[3].q()};
      texel_quad<D> t;
      for (int k = 0; k < 4; ++k) {
        const hls::scope corner{"texel", k};
        t[k] = hls::name_fields(unpack_texel<Fmt>(hls::name(hls::element(read, h.source[k]), "stored")));
      }
      auto out = blend<F>(t, h.fx, h.fy, h.border, Fmt == texel_format::rgb555, [&] { p.stage(); });
      p.stage();
      return out;
    });
    texel.valid = filtered.valid;
    texel.data = filtered.data;
    const bit advance = hls::name(running & held_valid & hit & filtered.ready, "advance");

    // Lookup: a new sample when the check stage is free or passes its sample on.
    sample.ready = running & !invalidate & (!held_valid | advance);
    const auto incoming = lookup(sample.data);
    hls::when(sample.fire(), [&] {
      for (int q = 0; q < 4; ++q) {
        tags[q].read(incoming.quadrant[q].set);
        texels[q].read(incoming.quadrant[q].slot);
      }
      held.next = incoming;
      held_valid.next = 1_c;
      retried.next = 0_c;
    }).elsewhen(advance, [&] { held_valid.next = 0_c; });

    // A miss: the first quadrant that misses names the line to read.
    quadrant_type target = h.quadrant[3];
    bit target_row = 1_c;
    for (int q = 2; q >= 0; --q) {
      hls::when(miss[q], [&] {
        target = h.quadrant[q];
        target_row = uint<1>(q >> 1);
      });
    }
    hls::when(missed, [&] {
      phase.next = cache_phase::refilling;
      refill_tag.next = target.tag;
      refill_set.next = target.set;
      refill_row.next = target_row;
      refill_odd.next = target.odd_first;
      requested.next = 0_c;
    });

    // Refill: one bank word a cycle; each is written the cycle after, when it arrives.
    const bit reading = hls::name(refilling & (requested < hls::constant<line_words>{}), "reading");
    bank_request<D> r;
    r.addr = hls::wrap<uint<texture_word_bits>>(refill_tag + requested);
    r.read = reading;
    bank = r;
    arriving.next = reading;
    arrival.next = requested;
    hls::when(reading, [&] { requested.next = hls::wrap<uint<count_bits>>(requested + 1_c); });
    const bit first_read = hls::name(refilling & (requested == 0_c), "first_read");
    const bit storing = hls::name(refilling & arriving, "storing");
    for (int q = 0; q < 4; ++q) {
      const hls::scope quadrant{"quadrant", q};
      const bit this_row = refill_row == uint<1>(q >> 1);
      hls::when(first_read & this_row, [&] { tags[q].write(refill_set, hls::cat(uint<1>(1), refill_tag)); });
      uint<slot_bits> slot = refill_set;  // the arriving word's texel (of this quadrant's parity)
      if constexpr (Fmt == texel_format::rgb555) {
        // Both halves of the word: the even texel to quadrant x parity 0, the odd to 1.
        if constexpr (Log2Line > 1) slot = hls::cat(refill_set, hls::bits<Log2Line - 2, 0>(arrival));
        const auto half = refill_odd ^ uint<1>(q & 1);
        hls::when(storing & this_row, [&] { texels[q].write(slot, hls::name(texel_of_word<Fmt>(bank_rdata, half), "refill_texel")); });
      } else {
        if constexpr (Log2Line > 1) slot = hls::cat(refill_set, hls::bits<Log2Line - 1, 1>(arrival));
        hls::when(storing & this_row & (hls::bit<0>(arrival) == uint<1>(q & 1)), [&] { texels[q].write(slot, bank_rdata); });
      }
    }
    // Second look, after a clear, or with the refill's last word (the texel RAMs read the word
    // being written): the held sample's tags and texels again.
    hls::when(replaying | (storing & !reading), [&] {
      for (int q = 0; q < 4; ++q) {
        tags[q].read(h.quadrant[q].set);
        texels[q].read(h.quadrant[q].slot);
      }
      retried.next = 1_c;
      phase.next = cache_phase::running;
    });

    // Clear: every set of every quadrant invalid, one set a cycle.
    hls::when(clearing, [&] {
      for (int q = 0; q < 4; ++q) tags[q].write(sweep, tag_word(0));
      sweep.next = hls::wrap<set_index>(sweep + 1_c);
      hls::when(sweep == hls::constant<sets - 1>{}, [&] { phase.next = cache_phase::replaying; });
    });
    hls::when(invalidate, [&] {
      phase.next = cache_phase::clearing;
      sweep.next = 0_c;
    });

    // Counts.
    cache_counts<D> n = c;
    auto counted = [&](uint<32>& k, const bit& event, const char* what) {
      hls::when(event, [&] { k = hls::name(hls::wrap<uint<32>>(k + 1_c), what, "_counted"); });
    };
    counted(n.hits, advance & !retried, "hits");
    counted(n.misses, advance & retried, "misses");
    counted(n.refills, missed, "refills");
    counted(n.stall_cycles, held_valid & !(running & hit), "stall_cycles");
    count.next = n;
    counts = c;
    idle = running & !held_valid & !filter.occupied();
  }
};

}  // namespace tailor::raster
