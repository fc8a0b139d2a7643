// Pixel formats and the packer: every preset against plain shifts (exhaustive where small),
// the grey14 words and byte enables the infrared fill writes, channel rounding, unpack.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <random>

#include "hls/verilog.hpp"
#include "raster/pixel_packer_unit.hpp"

namespace {

using namespace tailor::raster;
using V = hls::value_domain;
template <int W>
using u = hls::uint<W, V>;
using bit = u<1>;

static_assert(grey14::pixels_per_word == 2 && grey14::slot_bits == 16 && grey14::pad_bits == 2);
static_assert(rgb555::pixels_per_word == 2 && rgb555::data_bits == 15 && rgb555::position(0) == 10 && rgb555::position(2) == 0);
static_assert(rgb565::pixels_per_word == 2 && rgb565::pad_bits == 0 && rgb565::position(0) == 11 && rgb565::position(1) == 5);
static_assert(rgba8888::pixels_per_word == 1 && rgba8888::position(0) == 24 && rgba8888::position(3) == 0);
static_assert(grey_format<8>::pixels_per_word == 4 && grey_format<3>::slot_bits == 8 && grey_format<32>::pixels_per_word == 1);

TEST(PixelFormat, Names) {
  EXPECT_EQ(grey14::name(), "grey14");
  EXPECT_EQ(rgb555::name(), "rgb555");
  EXPECT_EQ(rgb565::name(), "rgb565");
  EXPECT_EQ(rgba8888::name(), "rgba8888");
  EXPECT_EQ((rgb_format<10, 10, 10>::name()), "rgb10_10_10");
}

// Plain-integer layouts, written out by hand per preset: what a host program would expect.
std::uint32_t reference_rgb555(unsigned r, unsigned g, unsigned b) { return (r << 10) | (g << 5) | b; }
std::uint32_t reference_rgb565(unsigned r, unsigned g, unsigned b) { return (r << 11) | (g << 5) | b; }

template <class F>
pixel<F, V> rgb(unsigned r, unsigned g, unsigned b) {
  pixel<F, V> p;
  p.r = hls::uint<F::channel_bits[0], V>(r);
  p.g = hls::uint<F::channel_bits[1], V>(g);
  p.b = hls::uint<F::channel_bits[2], V>(b);
  return p;
}

template <class F>
void expect_rgb_exhaustive(std::uint32_t (*reference)(unsigned, unsigned, unsigned)) {
  constexpr unsigned R = 1u << F::channel_bits[0], G = 1u << F::channel_bits[1], B = 1u << F::channel_bits[2];
  std::mt19937 rng(7);
  long wrong = 0;
  for (unsigned v = 0; v < R * G * B; ++v) {
    const unsigned r = v / (G * B), g = (v / B) % G, b = v % B;
    const unsigned other = rng() % (R * G * B);
    const unsigned r2 = other / (G * B), g2 = (other / B) % G, b2 = other % B;
    for (int slot = 0; slot < 2; ++slot) {
      word_pixels<F, V> px{rgb<F>(r, g, b), rgb<F>(r2, g2, b2)};
      if (slot == 1) std::swap(px[0], px[1]);
      const std::uint32_t want = slot == 0 ? reference(r, g, b) | reference(r2, g2, b2) << 16
                                           : reference(r2, g2, b2) | reference(r, g, b) << 16;
      const auto word = pack_word<F>(px);
      if (word.to_uint64() != want) ++wrong;
      const auto back = unpack_word<F>(static_cast<std::uint32_t>(want));
      for (int k = 0; k < 2; ++k) {
        if (!static_cast<bool>(back[k].r == px[k].r) || !static_cast<bool>(back[k].g == px[k].g) ||
            !static_cast<bool>(back[k].b == px[k].b))
          ++wrong;
      }
    }
  }
  EXPECT_EQ(wrong, 0) << F::name();
}

TEST(PixelPacker, Rgb555EveryPixelInEverySlot) {
  expect_rgb_exhaustive<rgb555>(reference_rgb555);
  // Bit 15 of each half is zero, whatever the pixels.
  const auto w = pack_word<rgb555>(word_pixels<rgb555, V>{rgb<rgb555>(31, 31, 31), rgb<rgb555>(31, 31, 31)});
  EXPECT_EQ(w.to_uint64(), 0x7fff7fffu);
}

TEST(PixelPacker, Rgb565EveryPixelInEverySlot) { expect_rgb_exhaustive<rgb565>(reference_rgb565); }

TEST(PixelPacker, Rgba8888Random) {
  std::mt19937 rng(11);
  for (int i = 0; i < 200000; ++i) {
    const unsigned r = rng() & 255, g = rng() & 255, b = rng() & 255, a = rng() & 255;
    pixel<rgba8888, V> p;
    p.r = u<8>(r);
    p.g = u<8>(g);
    p.b = u<8>(b);
    p.a = u<8>(a);
    const std::uint32_t want = r << 24 | g << 16 | b << 8 | a;
    ASSERT_EQ(pack_word<rgba8888>(word_pixels<rgba8888, V>{p}).to_uint64(), want);
    const auto back = unpack_word<rgba8888>(want)[0];
    ASSERT_EQ(back.r.to_uint64(), r);
    ASSERT_EQ(back.a.to_uint64(), a);
    ASSERT_EQ(back.g.to_uint64() << 8 | back.b.to_uint64(), g << 8 | b);
  }
}

pixel<grey14, V> grey(unsigned v) {
  pixel<grey14, V> p;
  p.grey = u<14>(v);
  return p;
}

// The infrared fill's own expressions (raster/fill_unit.hpp), which it will replace by
// pack_word() and byte_enables().
template <class D>
hls::uint<32, D> fill_word(const hls::uint<14, D>& p0, const hls::uint<14, D>& p1) {
  return hls::cat(hls::uint<2, D>(0_c), p1, hls::uint<2, D>(0_c), p0);
}
template <class D>
hls::uint<4, D> fill_enables(const hls::uint<1, D>& m0, const hls::uint<1, D>& m1) {
  return hls::cat(m1, m1, m0, m0);
}

TEST(PixelPacker, Grey14IsTheInfraredFillsWordBitForBit) {
  // Every value in each slot, the other slot random; every coverage.
  std::mt19937 rng(3);
  for (unsigned v = 0; v < (1u << 14); ++v) {
    const unsigned other = rng() & 0x3fff;
    for (int slot = 0; slot < 2; ++slot) {
      const unsigned p0 = slot == 0 ? v : other, p1 = slot == 0 ? other : v;
      const auto word = pack_word<grey14>(word_pixels<grey14, V>{grey(p0), grey(p1)});
      ASSERT_EQ(word.to_uint64(), fill_word(u<14>(p0), u<14>(p1)).to_uint64());
      ASSERT_EQ(word.to_uint64(), p1 << 16 | p0);
      const auto back = unpack_word<grey14>(word);
      ASSERT_EQ(back[0].grey.to_uint64(), p0);
      ASSERT_EQ(back[1].grey.to_uint64(), p1);
    }
  }
  for (int m = 0; m < 4; ++m) {
    const bit m0(m & 1), m1(m >> 1);
    EXPECT_EQ(byte_enables<grey14>(std::array<bit, 2>{m0, m1}).to_uint64(), fill_enables(m0, m1).to_uint64());
  }
}

// A block that writes a group's words with either the fill's expressions or the packer's.
template <bool Packer, class D>
struct grey_words : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<std::array<uint<14>, 6>> px{this, "px"};
  hls::in<std::array<bit, 6>> mask{this, "mask"};
  hls::out<std::array<uint<32>, 3>> word{this, "word"};
  hls::out<std::array<uint<4>, 3>> enable{this, "enable"};
  std::string module_name() const override { return "grey_words"; }

 protected:
  void behaviour() override {
    std::array<uint<32>, 3> w;
    std::array<uint<4>, 3> e;
    for (int b = 0; b < 3; ++b) {
      if constexpr (Packer) {
        w[b] = pack_word<grey14>(word_pixels<grey14, D>{pixel<grey14, D>{px[2 * b]}, pixel<grey14, D>{px[2 * b + 1]}});
        e[b] = byte_enables<grey14>(std::array<bit, 2>{mask[2 * b], mask[2 * b + 1]});
      } else {
        w[b] = fill_word(px[2 * b], px[2 * b + 1]);
        e[b] = fill_enables(mask[2 * b], mask[2 * b + 1]);
      }
    }
    word = w;
    enable = e;
  }
};
template <class D>
using by_hand = grey_words<false, D>;
template <class D>
using by_packer = grey_words<true, D>;

TEST(PixelPacker, Grey14KeepsTheFillsVerilog) {
  const auto hand = hls::net::emit_verilog(hls::trace<by_hand>()).front().text;
  const auto packer = hls::net::emit_verilog(hls::trace<by_packer>()).front().text;
  ASSERT_NE(hand.find("module grey_words"), std::string::npos);
  EXPECT_EQ(hand, packer);
}

TEST(PixelPacker, ByteEnablesFollowCoverage) {
  for (int m = 0; m < 4; ++m) {
    const std::array<bit, 2> c{bit(m & 1), bit(m >> 1)};
    const unsigned want = (m & 1 ? 0x3u : 0u) | (m & 2 ? 0xcu : 0u);
    EXPECT_EQ(byte_enables<rgb555>(c).to_uint64(), want);
    EXPECT_EQ(byte_enables<rgb565>(c).to_uint64(), want);
  }
  EXPECT_EQ(byte_enables<rgba8888>(std::array<bit, 1>{bit(1)}).to_uint64(), 0xfu);
  EXPECT_EQ(byte_enables<rgba8888>(std::array<bit, 1>{bit(0)}).to_uint64(), 0x0u);
  // Four grey8 pixels a word: a byte each.
  EXPECT_EQ(byte_enables<grey_format<8>>(std::array<bit, 4>{bit(1), bit(0), bit(1), bit(1)}).to_uint64(), 0xdu);
}

TEST(PixelPacker, PackSplitsPixelsIntoWordsInXOrder) {
  std::array<pixel<rgba8888, V>, 3> px;
  std::array<bit, 3> covered{bit(1), bit(0), bit(1)};
  for (int i = 0; i < 3; ++i) {
    px[i].r = u<8>(i + 1);
    px[i].g = u<8>(0);
    px[i].b = u<8>(0);
    px[i].a = u<8>(0x80 + i);
  }
  const auto p = pack<rgba8888, 3>(px, covered);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(p.word[i].to_uint64(), static_cast<std::uint64_t>((i + 1) << 24 | (0x80 + i)));
    EXPECT_EQ(p.byte_enable[i].to_uint64(), i == 1 ? 0u : 0xfu);
  }
  std::array<pixel<grey14, V>, 6> g{grey(1), grey(2), grey(3), grey(4), grey(5), grey(6)};
  const auto q = pack<grey14, 6>(g, std::array<bit, 6>{bit(1), bit(1), bit(0), bit(1), bit(1), bit(0)});
  EXPECT_EQ(q.word[1].to_uint64(), 4u << 16 | 3u);
  EXPECT_EQ(q.byte_enable[1].to_uint64(), 0xcu);
  EXPECT_EQ(q.byte_enable[2].to_uint64(), 0x3u);
}

// Round to nearest, ties up, then clamp to 0 .. 2^Bits - 1: the plain reference.
long reference_channel(long raw, int frac, int bits) {
  const long rounded = frac == 0 ? raw : (raw + (1L << (frac - 1))) >> frac;  // >> floors
  return std::clamp(rounded, 0L, (1L << bits) - 1);
}

TEST(PixelPacker, ChannelFromFixedRoundsAndSaturates) {
  for (long raw = -(1L << 11); raw < (1L << 11); ++raw) {
    const hls::sint<12, V> v(raw);
    ASSERT_EQ((channel_from_fixed<5, 4>(v).to_uint64()), static_cast<std::uint64_t>(reference_channel(raw, 4, 5))) << raw;
    ASSERT_EQ((channel_from_fixed<6, 5>(v).to_uint64()), static_cast<std::uint64_t>(reference_channel(raw, 5, 6))) << raw;
    ASSERT_EQ((channel_from_fixed<8, 0>(v).to_uint64()), static_cast<std::uint64_t>(reference_channel(raw, 0, 8))) << raw;
  }
  // 16 fraction bits, the geometric-visualisation planes: 15.5 rounds up to 16, 31.6 saturates.
  EXPECT_EQ((channel_from_fixed<5, 16>(hls::sint<24, V>(15 * 65536 + 32768)).to_uint64()), 16u);
  EXPECT_EQ((channel_from_fixed<5, 16>(hls::sint<24, V>(31 * 65536 + 40000)).to_uint64()), 31u);
  EXPECT_EQ((channel_from_fixed<5, 16>(hls::sint<24, V>(-1)).to_uint64()), 0u);
  // Unsigned input too.
  EXPECT_EQ((channel_from_fixed<4, 2>(hls::uint<8, V>(255)).to_uint64()), 15u);
  EXPECT_EQ((channel_from_fixed<4, 2>(hls::uint<8, V>(5)).to_uint64()), 1u);
  // A fixed-point value's own fraction bits add to Frac: 9 of its own and 3 more, 12 in all.
  for (long raw = -(1L << 11); raw < (1L << 11); ++raw) {
    const auto f = hls::from_raw<hls::sfixed<12, 3>>(hls::sint<12, V>(raw));
    ASSERT_EQ((channel_from_fixed<5, 3>(f).to_uint64()), (channel_from_fixed<5, 12>(hls::sint<12, V>(raw)).to_uint64())) << raw;
  }
}

// The block: colours in, the words a cycle later, against rounding and shifts by hand.
TEST(PixelPacker, Rgb555BlockWritesTheRoundedWords) {
  using S = packer_shape<rgb555, 2, 24, 16>;
  pixel_packer<S, V> b;
  b.commit(true);
  b.commit(true);
  std::mt19937 rng(13);
  std::uint64_t checked = 0;
  std::optional<std::pair<std::uint32_t, unsigned>> pending;  // word and enables due out
  for (int t = 0; t < 2000; ++t) {
    colour_group<S, V> g;
    g.word = hls::uint<19, V>(rng() % (1 << 19));
    std::uint32_t want = 0;
    unsigned enables = 0;
    for (int i = 0; i < 2; ++i) {
      std::uint32_t px = 0;
      for (int c = 0; c < 3; ++c) {
        const long raw = static_cast<long>(rng() % (40 << 16)) - (4 << 16);  // below 0 to past 31
        g.colour[i][c] = hls::sint<24, V>(raw);
        px = px << 5 | static_cast<std::uint32_t>(reference_channel(raw, 16, 5));
      }
      const bool cover = rng() % 4 != 0;
      g.covered[i] = bit(cover);
      want |= px << 16 * i;
      enables |= cover ? 3u << 2 * i : 0u;
    }
    b.in.valid = bit(1);
    b.in.data = g;
    b.out.ready = bit(1);
    b.tick();
    if (pending) {
      ASSERT_TRUE(static_cast<bool>(b.out.valid));
      const auto w = static_cast<std::array<bank_request<V>, 1>>(b.out.data)[0];
      EXPECT_EQ(w.wdata.to_uint64(), pending->first);
      EXPECT_EQ(w.byte_enable.to_uint64(), pending->second);
      EXPECT_EQ(static_cast<bool>(w.write), pending->second != 0);
      ++checked;
    }
    pending = {want, enables};
    b.commit();
  }
  EXPECT_EQ(checked, 1999u);
}

}  // namespace
