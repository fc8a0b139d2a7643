// The geometric-visualisation pixel units in three views (cycle model, netlist, Verilated RTL):
// the packers on random streams with back-pressure, the depth units against a bank that answers
// each read the cycle after, with repeated words, new frames and tag wraps.
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "Vdepth_unit_d16_adapter.hpp"
#include "Vdepth_unit_d16_w64_adapter.hpp"
#include "Vdepth_unit_d24_adapter.hpp"
#include "Vdepth_unit_d24_w64_adapter.hpp"
#include "Vpixel_packer_grey14_n6_adapter.hpp"
#include "Vpixel_packer_rgb555_adapter.hpp"
#include "Vpixel_packer_rgba8888_n2_adapter.hpp"
#include "raster/depth_unit.hpp"
#include "raster/pixel_packer_unit.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor;
using tb::block_cosim;
using tb::rtl_view;

template <class D>
using packer_rgb555 = raster::pixel_packer<raster::packer_shape<raster::rgb555, 2, 24, 16>, D>;
template <class D>
using packer_rgba8888 = raster::pixel_packer<raster::packer_shape<raster::rgba8888, 2, 20, 8>, D>;
template <class D>
using packer_grey14 = raster::pixel_packer<raster::packer_shape<raster::grey14, 6, 24, 9>, D>;
template <class D>
using depth_d16 = raster::depth_unit<raster::depth_buffer<raster::depth16, 64>, D>;
template <class D>
using depth_d24 = raster::depth_unit<raster::depth_buffer<raster::depth24, 64>, D>;
template <class D>
using depth_d16_gv = raster::depth_unit<raster::gv_depth_buffer<raster::depth16>, D>;
template <class D>
using depth_d24_gv = raster::depth_unit<raster::gv_depth_buffer<raster::depth24>, D>;

template <class Cosim>
void expect_pass(const Cosim& c, std::uint64_t cycles, std::optional<tb::stimulus> s = std::nullopt) {
  const auto r = c.run({.cycles = cycles}, s, {.seed = 5, .valid_probability = 0.6, .ready_probability = 0.6});
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_EQ(r.views, 3u);
  EXPECT_GE(r.cycles, cycles);
  std::printf("[ cosim    ] %s\n", r.report().c_str());
}

TEST(GvPixelUnits, PackerRgb555Random) { expect_pass(block_cosim<packer_rgb555>().with_rtl<Vpixel_packer_rgb555_adapter, rtl_view>(), 20000); }
TEST(GvPixelUnits, PackerRgba8888Random) {
  expect_pass(block_cosim<packer_rgba8888>().with_rtl<Vpixel_packer_rgba8888_n2_adapter, rtl_view>(), 20000);
}
TEST(GvPixelUnits, PackerGrey14SixLanesRandom) {
  expect_pass(block_cosim<packer_grey14>().with_rtl<Vpixel_packer_grey14_n6_adapter, rtl_view>(), 20000);
}

// What the depth unit's run covered, seen from the cycle model's outputs.
struct depth_coverage {
  std::uint64_t forwards = 0, clears = 0, passes = 0, results = 0, frames = 0;
};

// Random streams (the harness's), with the words folded onto a few so that they repeat and
// the depths onto a few values so that they tie, a frame now and then (held until taken), and
// a bank of the buffer's size that answers the read of the cycle before and applies writes.
template <class Cosim>
tb::stimulus depth_stimulus(const Cosim& c, int pixels, std::size_t words, std::shared_ptr<depth_coverage> seen) {
  auto random = tb::random_stimulus(c.harness().inputs(), c.harness().outputs(), {.seed = 8, .valid_probability = 0.8, .ready_probability = 0.7});
  const auto word = c.input("in_data_word"), frame_valid = c.input("frame_valid"), base = c.input("base"),
             rdata = c.input("bank_rdata"), func = c.input("func");
  std::vector<std::size_t> depth;
  for (int k = 0; k < pixels; ++k) depth.push_back(c.input("in_data_depth_" + std::to_string(k)));
  const auto frame_ready = c.output("frame_ready"), read = c.output("bank_read"), write = c.output("bank_write"),
             addr = c.output("bank_addr"), wdata = c.output("bank_wdata"), forwards = c.output("counts_forwards"),
             clears = c.output("counts_clears"), out_valid = c.output("out_valid"), pass0 = c.output("out_data_pass_0");
  constexpr std::uint64_t bank_base = 0x40;
  return [=, bank = std::vector<std::uint32_t>(words, 0x5a5a5a5a), pending = false, rng = std::mt19937(12),
          last_forwards = std::uint64_t{0}](std::uint64_t cycle, std::vector<hls::u128>& in,
                                             const std::vector<hls::u128>& prev) mutable {
    random(cycle, in, prev);
    // A value held for the stream is folded the same way every cycle, so it stays held.
    in[word] = in[word] & (in[word] & 0x100 ? 0x3 : 0x3f);
    for (const auto d : depth) in[d] = in[d] & 0x80 ? in[d] & 0x7 : in[d];
    if (in[func] % 2) in[func] = in[func] % 4 == 1 ? 1 : 3;  // LESS and LEQUAL half the time
    in[base] = bank_base;
    if (cycle > 0) {
      if (pending && prev[frame_ready]) {
        pending = false;
        ++seen->frames;
      }
      if (prev[write]) bank.at(static_cast<std::size_t>(prev[addr] - bank_base)) = static_cast<std::uint32_t>(prev[wdata]);
      in[rdata] = prev[read] ? bank.at(static_cast<std::size_t>(prev[addr] - bank_base)) : rng();
      if (prev[forwards] > last_forwards) ++seen->forwards;
      last_forwards = static_cast<std::uint64_t>(prev[forwards]);
      seen->clears = static_cast<std::uint64_t>(prev[clears]);
      seen->results += prev[out_valid] ? 1 : 0;
      seen->passes += prev[out_valid] && prev[pass0] ? 1 : 0;
    }
    if (!pending && rng() % 400 == 0) pending = true;
    in[frame_valid] = pending;
  };
}

template <class Cosim>
void expect_depth_pass(const Cosim& c, int pixels, std::size_t words, std::uint64_t cycles, bool wraps = true) {
  auto seen = std::make_shared<depth_coverage>();
  expect_pass(c, cycles, depth_stimulus(c, pixels, words, seen));
  std::printf("[ cosim    ] %llu frames, %llu real clears, %llu cycles with a forward, %llu cycles offering a result (%llu passing pixel 0)\n",
              static_cast<unsigned long long>(seen->frames), static_cast<unsigned long long>(seen->clears),
              static_cast<unsigned long long>(seen->forwards), static_cast<unsigned long long>(seen->results),
              static_cast<unsigned long long>(seen->passes));
  if (wraps) EXPECT_GT(seen->clears, 0u);  // a tag wrapped: the real clear ran
  EXPECT_GT(seen->forwards, 0u);  // a read met the write in front of it
  EXPECT_GT(seen->passes, 0u);
  EXPECT_LT(seen->passes, seen->results);
}

TEST(GvPixelUnits, DepthUnit16WithABank) {
  expect_depth_pass(block_cosim<depth_d16>().with_rtl<Vdepth_unit_d16_w64_adapter, rtl_view>(), 2, 64, 40000);
}
TEST(GvPixelUnits, DepthUnit24WithABank) {
  expect_depth_pass(block_cosim<depth_d24>().with_rtl<Vdepth_unit_d24_w64_adapter, rtl_view>(), 1, 64, 200000);
}
// The shipped modules (rtl/) at 512x384: the clear after reset (98,304 and 196,608 cycles),
// then frames; the 16-bit unit's tags wrap and it clears again.
TEST(GvPixelUnits, ShippedDepthUnit16) {
  expect_depth_pass(block_cosim<depth_d16_gv>().with_rtl<Vdepth_unit_d16_adapter, rtl_view>(), 2,
                    raster::gv_depth_buffer<raster::depth16>::words, 230000);
}
TEST(GvPixelUnits, ShippedDepthUnit24) {
  expect_depth_pass(block_cosim<depth_d24_gv>().with_rtl<Vdepth_unit_d24_adapter, rtl_view>(), 1,
                    raster::gv_depth_buffer<raster::depth24>::words, 230000, false);
}

}  // namespace
