// Texture sampling: the C-sim function against a double-precision reference, and the
// sampler's cycle model against the function on random and span-like streams with
// back-pressure; prints the texel cache's hit rates on spans over a 256x256 texture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "hls/trace.hpp"
#include "raster/texture_sampler.hpp"
#include "tests/raster/texture_streams.hpp"

namespace {

using namespace tailor;
using namespace tailor::raster;
using namespace tailor::test;
using V = hls::value_domain;
constexpr int I = 10, F = 8;
using request = sample_request<I, F, V>;

// The reference: the texel centres at integers + 1/2, weights from the real distance, the
// channels of each texel decoded here on their own; GL_CLAMP's border (clamp and border with
// bilinear): the coordinate clamped to [0, side] first, a texel beyond the edge (0, 0, 0, 0),
// an opaque format's alpha 255 all the same.
std::array<double, 4> reference(texel_format fmt, const request& s, const std::vector<std::uint32_t>& bank) {
  const auto& t = s.texture;
  const int lw = std::min<int>(static_cast<int>(t.log2_width.to_uint64()), 10);
  const int lh = std::min<int>(static_cast<int>(t.log2_height.to_uint64()), 10);
  const bool bilinear = static_cast<bool>(t.bilinear);
  auto texel = [&](long x, long y) {
    const std::uint64_t n = (static_cast<std::uint64_t>(y) << lw) + static_cast<std::uint64_t>(x);
    const std::uint64_t base = t.base.to_uint64();
    std::array<double, 4> c{};
    if (fmt == texel_format::rgb555) {
      const std::uint32_t w = bank[(base + n / 2) % bank.size()];
      const std::uint32_t h = (n % 2) ? w >> 16 : w & 0xffff;
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t five = (h >> (10 - 5 * k)) & 31;
        c[static_cast<std::size_t>(k)] = static_cast<double>((five << 3) | (five >> 2));
      }
      c[3] = 255;
    } else {
      const std::uint32_t w = bank[(base + n) % bank.size()];
      for (int k = 0; k < 4; ++k) c[static_cast<std::size_t>(k)] = static_cast<double>((w >> (8 * k)) & 255);
    }
    return c;
  };
  auto place = [](long i, int log2_side, bool clamp) {
    const long side = 1L << log2_side;
    if (clamp) return std::clamp(i, 0L, side - 1);
    return ((i % side) + side) % side;
  };
  double u = static_cast<double>(s.u.raw_int().to_int64()) / (1 << F), v = static_cast<double>(s.v.raw_int().to_int64()) / (1 << F);
  const bool border_u = bilinear && static_cast<bool>(t.clamp_u) && static_cast<bool>(t.border_u);
  const bool border_v = bilinear && static_cast<bool>(t.clamp_v) && static_cast<bool>(t.border_v);
  // The coordinate's range ends one step below 1024 texels.
  const double top = 1024.0 - 1.0 / (1 << F);
  if (border_u) u = std::clamp(u, 0.0, std::min<double>(1L << lw, top));
  if (border_v) v = std::clamp(v, 0.0, std::min<double>(1L << lh, top));
  const double cu = bilinear ? u - 0.5 : u, cv = bilinear ? v - 0.5 : v;
  const double fu = std::floor(cu), fv = std::floor(cv);
  const double au = bilinear ? cu - fu : 0, av = bilinear ? cv - fv : 0;
  const long x0 = place(static_cast<long>(fu), lw, static_cast<bool>(t.clamp_u)), x1 = place(static_cast<long>(fu) + 1, lw, static_cast<bool>(t.clamp_u));
  const long y0 = place(static_cast<long>(fv), lh, static_cast<bool>(t.clamp_v)), y1 = place(static_cast<long>(fv) + 1, lh, static_cast<bool>(t.clamp_v));
  auto t00 = texel(x0, y0), t10 = texel(x1, y0), t01 = texel(x0, y1), t11 = texel(x1, y1);
  const bool out_x0 = border_u && fu < 0, out_x1 = border_u && fu + 1 > (1L << lw) - 1;
  const bool out_y0 = border_v && fv < 0, out_y1 = border_v && fv + 1 > (1L << lh) - 1;
  const double opaque_alpha = fmt == texel_format::rgb555 ? 255 : 0;
  auto to_border = [&](std::array<double, 4>& c, bool out) {
    if (out) c = {0, 0, 0, opaque_alpha};
  };
  to_border(t00, out_x0 || out_y0);
  to_border(t10, out_x1 || out_y0);
  to_border(t01, out_x0 || out_y1);
  to_border(t11, out_x1 || out_y1);
  std::array<double, 4> out{};
  for (std::size_t k = 0; k < 4; ++k)
    out[k] = (1 - au) * (1 - av) * t00[k] + au * (1 - av) * t10[k] + (1 - au) * av * t01[k] + au * av * t11[k];
  return out;
}

std::array<std::uint64_t, 4> channels(const rgba8<V>& c) { return {c.r.to_uint64(), c.g.to_uint64(), c.b.to_uint64(), c.a.to_uint64()}; }

template <texel_format Fmt>
void check_against_reference(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto bank = random_bank(rng);
  const auto textures = random_textures<Fmt>(rng, 12);
  double worst = 0;
  long samples = 0;
  for (const auto& s : random_requests<I, F>(rng, textures, 20000)) {
    const auto got = channels(sample_texel<Fmt>(s, bank_reader{&bank}));
    const auto want = reference(Fmt, s, bank);
    for (std::size_t k = 0; k < 4; ++k) {
      const double error = std::abs(static_cast<double>(got[k]) - want[k]);
      worst = std::max(worst, error);
      if (!static_cast<bool>(s.texture.bilinear)) ASSERT_EQ(static_cast<double>(got[k]), want[k]) << "nearest, channel " << k;
      else ASSERT_LE(error, 0.5 + 1e-9) << "bilinear, channel " << k << " u " << s.u.raw_int().to_int64() << " v " << s.v.raw_int().to_int64();
    }
    ++samples;
  }
  std::printf("[ texture  ] %s: %ld samples, largest difference from the reference %.4f\n", format_name(Fmt), samples, worst);
}

}  // namespace

TEST(Texture, Rgb555MatchesTheReference) { check_against_reference<texel_format::rgb555>(1); }
TEST(Texture, Rgba8888MatchesTheReference) { check_against_reference<texel_format::rgba8888>(2); }

TEST(Texture, ExpandsFiveBitsByReplicationAndRoundsTiesUp) {
  // One texel row: 0, 31 and 17 in each channel of RGB555.
  std::vector<std::uint32_t> bank(1 << 19, 0);
  bank[100] = (31u << 10 | 31u << 5 | 31u) << 16;  // texel 0 black, texel 1 white
  request s{};
  s.texture.base = hls::uint<19>(100);
  s.texture.log2_width = hls::uint<4>(1);
  s.texture.clamp_u = hls::uint<1>(1);
  s.texture.clamp_v = hls::uint<1>(1);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(256 + 128));  // the centre of texel 1
  EXPECT_EQ(sample_texel<texel_format::rgb555>(s, bank_reader{&bank}).g.to_uint64(), 255u);
  s.texture.bilinear = hls::uint<1>(1);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(256));  // halfway between: 127.5 rounds up
  const auto mid = sample_texel<texel_format::rgb555>(s, bank_reader{&bank});
  EXPECT_EQ(mid.r.to_uint64(), 128u);
  EXPECT_EQ(mid.a.to_uint64(), 255u);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(-5000));  // clamped to texel 0
  EXPECT_EQ(sample_texel<texel_format::rgb555>(s, bank_reader{&bank}).b.to_uint64(), 0u);
  // GL_CLAMP: at u = 2 texels (the right edge of this 2-texel row), and far beyond it, half
  // texel 1 (white) and half the border (black); at u = 1/2, texel 0 alone.
  s.texture.border_u = hls::uint<1>(1);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(512));
  EXPECT_EQ(sample_texel<texel_format::rgb555>(s, bank_reader{&bank}).g.to_uint64(), 128u);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(5000));  // clamped to the edge, 2
  EXPECT_EQ(sample_texel<texel_format::rgb555>(s, bank_reader{&bank}).g.to_uint64(), 128u);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(128));
  EXPECT_EQ(sample_texel<texel_format::rgb555>(s, bank_reader{&bank}).g.to_uint64(), 0u);
  s.texture.border_u = hls::uint<1>(0);
  bank[100] = 17u << 10;
  s.texture.bilinear = hls::uint<1>(0);
  s.u = texel_coordinate<I, F, V>::from_raw_int(hls::sint<19>(0));
  EXPECT_EQ(sample_texel<texel_format::rgb555>(s, bank_reader{&bank}).r.to_uint64(), (17u << 3) | (17u >> 2));
}

namespace {

template <template <class> class B, texel_format Fmt>
void check_block_equals_function(std::uint64_t seed, bool coherent, double invalidate = 0) {
  std::mt19937_64 rng(seed);
  auto bank = random_bank(rng);
  const auto textures = random_textures<Fmt>(rng, 6);
  const auto requests = coherent ? span_requests<I, F>(rng, textures, 300) : random_requests<I, F>(rng, textures, 6000);
  B<V> block;
  sampler_driver<B<V>> driver{block, bank, seed};
  const auto out = driver.run(requests, 0.8, 0.7, invalidate);
  ASSERT_EQ(out.size(), requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const auto want = channels(sample_texel<Fmt>(requests[i], bank_reader{&bank}));
    ASSERT_EQ(channels(out[i]), want) << "sample " << i;
  }
  const auto& c = static_cast<const cache_counts<V>&>(block.count);
  EXPECT_EQ(c.hits.to_uint64() + c.misses.to_uint64(), requests.size());
  EXPECT_GE(c.refills.to_uint64(), c.misses.to_uint64());
  std::printf("[ texture  ] %s %s: %zu samples, %llu hits, %llu misses, %llu refills, %llu stall cycles, %llu cycles\n",
              block.module_name().c_str(), coherent ? "spans" : "random", requests.size(),
              static_cast<unsigned long long>(c.hits.to_uint64()), static_cast<unsigned long long>(c.misses.to_uint64()),
              static_cast<unsigned long long>(c.refills.to_uint64()), static_cast<unsigned long long>(c.stall_cycles.to_uint64()),
              static_cast<unsigned long long>(driver.cycles));
}

template <class D>
using shipped = texture_sampler<texel_format::rgb555, I, F, 7, 3, D>;
template <class D>
using tiny_rgb555 = texture_sampler<texel_format::rgb555, I, F, 1, 1, D>;  // two sets of 2-texel lines: conflicts everywhere
template <class D>
using small_rgba = texture_sampler<texel_format::rgba8888, I, F, 2, 2, D>;
template <class D>
using rgba = texture_sampler<texel_format::rgba8888, I, F, 6, 3, D>;

}  // namespace

TEST(TextureSampler, ShippedRandom) { check_block_equals_function<shipped, texel_format::rgb555>(11, false); }
TEST(TextureSampler, ShippedSpans) { check_block_equals_function<shipped, texel_format::rgb555>(12, true); }
TEST(TextureSampler, TinyCacheRandom) { check_block_equals_function<tiny_rgb555, texel_format::rgb555>(13, false); }
TEST(TextureSampler, TinyCacheSpans) { check_block_equals_function<tiny_rgb555, texel_format::rgb555>(14, true); }
TEST(TextureSampler, Rgba8888SmallRandom) { check_block_equals_function<small_rgba, texel_format::rgba8888>(15, false); }
TEST(TextureSampler, Rgba8888SmallSpans) { check_block_equals_function<small_rgba, texel_format::rgba8888>(16, true); }
TEST(TextureSampler, Rgba8888Spans) { check_block_equals_function<rgba, texel_format::rgba8888>(17, true); }

// Invalidates at any moment (mid-refill, mid-sweep, with a sample held): the same texels.
TEST(TextureSampler, InvalidatesAtAnyMoment) { check_block_equals_function<shipped, texel_format::rgb555>(18, true, 0.01); }
TEST(TextureSampler, InvalidatesAtAnyMomentSmall) { check_block_equals_function<small_rgba, texel_format::rgba8888>(19, false, 0.02); }

TEST(TextureSampler, InvalidateSeesTheReloadedTexture) {
  std::mt19937_64 rng(21);
  auto bank = random_bank(rng);
  // A 32x32 texture: its 1024 texels fit the cache's 2048.
  texture_descriptor<V> t{};
  t.base = hls::uint<19>(0x2345);
  t.log2_width = hls::uint<4>(5);
  t.log2_height = hls::uint<4>(5);
  t.bilinear = hls::uint<1>(1);
  const auto requests = span_requests<I, F>(rng, {t}, 40);
  shipped<V> block;
  sampler_driver<shipped<V>> driver{block, bank, 21};
  driver.run(requests, 1, 1);
  const auto misses_before = static_cast<const cache_counts<V>&>(block.count).misses.to_uint64();
  // The same samples again: the cache holds their lines, so nothing more misses.
  auto again = driver.run(requests, 1, 1);
  EXPECT_EQ(static_cast<const cache_counts<V>&>(block.count).misses.to_uint64(), misses_before);
  // New contents in the bank: without an invalidate the cache still answers with the old.
  const auto old_bank = bank;
  for (auto& w : bank) w = static_cast<std::uint32_t>(rng()) & 0x7fff7fff;
  std::size_t stale = 0;
  auto stale_out = driver.run(requests, 1, 1);
  for (std::size_t i = 0; i < requests.size(); ++i)
    stale += channels(stale_out[i]) == channels(sample_texel<texel_format::rgb555>(requests[i], bank_reader{&old_bank}));
  EXPECT_EQ(stale, requests.size());
  driver.invalidate();
  const auto fresh = driver.run(requests, 0.9, 0.8);
  for (std::size_t i = 0; i < requests.size(); ++i)
    ASSERT_EQ(channels(fresh[i]), channels(sample_texel<texel_format::rgb555>(requests[i], bank_reader{&bank}))) << i;
}

TEST(TextureSampler, TracesInTheGeneratorsDomain) {
  const auto design = hls::trace<shipped>();
  EXPECT_EQ(design.top().name, "texture_sampler_rgb555_s128_l8");
  EXPECT_EQ(design.top().memories.size(), 8u);  // four tag RAMs and four texel RAMs
}

// The figure docs/raster.md quotes: hit rates of the shipped sampler on spans over a 256x256
// RGB555 texture, bilinear, repeat, every sample offered and every texel taken at once.
TEST(TextureSampler, HitRatesOnSpans) {
  std::mt19937_64 rng(31);
  auto bank = random_bank(rng);
  texture_descriptor<V> t{};
  t.base = hls::uint<19>(0x1000);
  t.log2_width = hls::uint<4>(8);
  t.log2_height = hls::uint<4>(8);
  t.bilinear = hls::uint<1>(1);
  std::printf("[ texture  ] %s, 256x256 RGB555 texture, bilinear, spans of 256 pixels, 128 lines\n", shipped<V>{}.module_name().c_str());
  std::printf("[ texture  ] %-9s %-8s %9s %9s %9s %12s %14s\n", "texels/px", "angle", "samples", "hit rate", "refills",
              "stall cycles", "cycles/sample");
  for (double angle : {0.0, 30.0}) {
    for (double step : {0.25, 0.5, 1.0, 2.0}) {
      const auto requests = screen_requests<I, F>(t, 256, 128, step, angle);
      shipped<V> block;
      sampler_driver<shipped<V>> driver{block, bank, 31};
      const auto out = driver.run(requests, 1, 1);
      ASSERT_EQ(out.size(), requests.size());
      const auto& c = static_cast<const cache_counts<V>&>(block.count);
      const double n = static_cast<double>(requests.size());
      std::printf("[ texture  ] %-9.2f %-8.0f %9zu %8.2f%% %9llu %12llu %14.3f\n", step, angle, requests.size(),
                  100.0 * static_cast<double>(c.hits.to_uint64()) / n, static_cast<unsigned long long>(c.refills.to_uint64()),
                  static_cast<unsigned long long>(c.stall_cycles.to_uint64()), static_cast<double>(driver.busy_cycles) / n);
      EXPECT_EQ(c.hits.to_uint64() + c.misses.to_uint64(), requests.size());
    }
  }
}
