// The geometric visualisation's blocks in three views (cycle model, netlist, Verilated RTL)
// and against the untimed function: random stimulus with back-pressure, directed edge cases,
// and a broken emitter caught.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <tuple>

#include "Vperspective_divider_gv_adapter.hpp"
#include "Vperspective_divider_gv_fault_adapter.hpp"
#include "Vsetup_serial_gv_adapter.hpp"
#include "Vspan_walker_gv_adapter.hpp"
#include "raster/perspective_divider.hpp"
#include "raster/setup_units.hpp"
#include "raster/walker_unit.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor;
using V = hls::value_domain;
using F = raster::perspective_format_gv;
using sample = raster::perspective_sample<F::s_width, F::q_frac, V>;
using coords = raster::texel_coords<F::uv_width, V>;
using tb::block_cosim;
using tb::rtl_view;
using hls::u128;

template <class D>
using divider_gv = raster::perspective_divider_gv<D>;
template <class D>
using setup_serial_gv = raster::setup_serial<raster::gv_config, D>;
template <class D>
using walker_gv = raster::span_walker<raster::gv_config, D>;

// u repeats (wraps out of range) where `repeat` has bit 0, v where it has bit 1.
sample make_sample(long long s, long long t, long long q, unsigned repeat) {
  sample in;
  in.s = hls::sint<F::s_width>(s);
  in.t = hls::sint<F::s_width>(t);
  in.q = hls::uint<F::q_width>(static_cast<unsigned long long>(q));
  in.repeat_u = hls::uint<1>(repeat & 1);
  in.repeat_v = hls::uint<1>((repeat >> 1) & 1);
  return in;
}

// Edge cases (q = 0, the smallest and largest q, powers of two and their neighbours, s at 0,
// at its limits and at the edge of u's range) and then random samples, q log-uniform and s
// mostly where u is in range; each axis repeating or clamping.
std::vector<sample> directed_samples() {
  constexpr long long s_max = (1ll << (F::s_width - 1)) - 1, s_min = -s_max - 1, q_top = (1ll << F::q_width) - 1;
  std::vector<long long> qs = {0, 1, 2, 3, q_top, q_top - 1, 3ll << 22, 5ll << 21};
  for (int p = 1; p < F::q_width; ++p) qs.insert(qs.end(), {(1ll << p) - 1, 1ll << p, (1ll << p) + 1});
  std::vector<sample> out;
  for (const long long q : qs) {
    const long long edge = std::min(s_max, q << (F::uv_width - 1 - F::uv_frac));  // s/q at u's largest
    for (const long long s : {0ll, 1ll, -1ll, s_max, s_min, edge, -edge, edge - 1, 1 - edge, edge / 2, -edge / 3})
      for (unsigned repeat = 0; repeat < 4; ++repeat) out.push_back(make_sample(s, std::clamp(-s - 1, s_min, s_max), q, repeat));
  }
  std::mt19937_64 rng(17);
  auto uniform = [&](long long lo, long long hi) { return std::uniform_int_distribution<long long>(lo, hi)(rng); };
  for (int i = 0; i < 20000; ++i) {
    const long long q = uniform(0, q_top) >> uniform(0, F::q_width);
    const long long band = std::min(s_max, (q << (F::uv_width - 1 - F::uv_frac)) + q);
    auto s_of = [&] { return uniform(0, 7) == 0 ? uniform(s_min, s_max) : uniform(-band, band); };
    out.push_back(make_sample(s_of(), s_of(), q, static_cast<unsigned>(uniform(0, 3))));
  }
  return out;
}

struct ports {
  std::map<std::string, std::size_t> in, out;
  explicit ports(const hls::net::design& d) {
    for (std::size_t i = 0; i < d.top().inputs.size(); ++i) in[d.top().inputs[i].name] = i;
    for (std::size_t i = 0; i < d.top().outputs.size(); ++i) out[d.top().outputs[i].name] = i;
  }
};

}  // namespace

TEST(GvBlocksCosim, PerspectiveDividerRandomWithBackPressure) {
  const auto c = block_cosim<divider_gv>().with_rtl<Vperspective_divider_gv_adapter, rtl_view>();
  for (const auto& [seed, valid, ready] : {std::tuple{3u, 0.6, 0.6}, std::tuple{4u, 1.0, 0.3}, std::tuple{5u, 0.9, 1.0}}) {
    const auto r = c.run({.cycles = 100000, .fst_on_mismatch = "perspective_divider_gv.fst"}, std::nullopt,
                         {.seed = seed, .valid_probability = valid, .ready_probability = ready});
    EXPECT_TRUE(r.passed()) << r.report();
    EXPECT_EQ(r.cycles, 100000u);
    EXPECT_EQ(r.views, 3u);
    std::printf("[ cosim    ] %s\n", r.report().c_str());
  }
}

// The setup and the walk, written once, at the gv configuration's widths: random triangles and
// records with back-pressure, every cycle in three views.
template <class Cosim>
void expect_random_pass(const Cosim& c, unsigned seed) {
  const auto r = c.run({.cycles = 20000}, std::nullopt, {.seed = seed, .valid_probability = 0.6, .ready_probability = 0.6});
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_EQ(r.views, 3u);
  std::printf("[ cosim    ] %s\n", r.report().c_str());
}

TEST(GvBlocksCosim, SetupSerialAtGvWidthsRandom) {
  expect_random_pass(block_cosim<setup_serial_gv>().with_rtl<Vsetup_serial_gv_adapter, rtl_view>(), 7);
}

TEST(GvBlocksCosim, WalkerAtGvWidthsRandom) {
  expect_random_pass(block_cosim<walker_gv>().with_rtl<Vspan_walker_gv_adapter, rtl_view>(), 8);
}

TEST(GvBlocksCosim, PerspectiveDividerDirectedEqualsTheFunction) {
  // Every sample in order, offered three cycles in four, texel_ready low one cycle in three
  // and for a run of 40 cycles now and then: each view every cycle, and each result taken is
  // what perspective_divide() gives for its sample.
  const auto c = block_cosim<divider_gv>().with_rtl<Vperspective_divider_gv_adapter, rtl_view>();
  const ports p(c.design());
  struct state {
    std::vector<sample> items = directed_samples();
    std::size_t next = 0, received = 0, wrong = 0;
    bool offered = false, ready = false;
    std::string first_wrong;
  };
  auto st = std::make_shared<state>();
  std::mt19937 rng(9);
  tb::stimulus stim = [&, st, rng](std::uint64_t cycle, std::vector<u128>& in, const std::vector<u128>& prev) mutable {
    if (st->offered && prev[p.out.at("sample_ready")]) ++st->next;
    if (st->ready && prev[p.out.at("texel_valid")]) {
      coords got;
      got.u = hls::sint<F::uv_width>::from_bits(prev[p.out.at("texel_data_u")]);
      got.v = hls::sint<F::uv_width>::from_bits(prev[p.out.at("texel_data_v")]);
      const auto expected = raster::perspective_divide<F>(st->items.at(st->received));
      if (hls::leaf_bits(got) != hls::leaf_bits(expected) && st->wrong++ == 0)
        st->first_wrong = "result " + std::to_string(st->received) + ": u " + std::to_string(got.u.to_int64()) + " v " +
                          std::to_string(got.v.to_int64()) + ", the function " + std::to_string(expected.u.to_int64()) + " " +
                          std::to_string(expected.v.to_int64());
      ++st->received;
    }
    std::fill(in.begin(), in.end(), 0);
    st->offered = cycle >= 20 && st->next < st->items.size() && rng() % 4 != 0;
    in[p.in.at("sample_valid")] = st->offered;
    if (st->next < st->items.size()) {
      auto copy = st->items[st->next];
      hls::for_each_leaf(copy, [&](auto& leaf, const std::string& suffix, const std::string&) {
        in[p.in.at("sample_data" + suffix)] = leaf.to_bits();
      });
    }
    st->ready = cycle % 1000 >= 40 && rng() % 3 != 0;
    in[p.in.at("texel_ready")] = st->ready;
  };
  const std::uint64_t cycles = st->items.size() * 2 + 2000;
  const auto r = c.run({.cycles = cycles}, stim);
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_EQ(r.views, 3u);
  EXPECT_EQ(st->received, st->items.size());  // every sample came out, once
  EXPECT_EQ(st->wrong, 0u) << st->first_wrong;
  std::printf("[ cosim    ] %s\n[ cosim    ] %zu samples through the divider, every result the function's\n", r.report().c_str(),
              st->received);
}

TEST(GvBlocksCosim, BrokenEmitIsCaught) {
  // The RTL emitted with its first adder (u's rounding) printed as a subtractor.
  const std::string fst = "perspective_divider_gv_fault.fst";
  std::filesystem::remove(fst);
  const auto c = block_cosim<divider_gv>().with_rtl<Vperspective_divider_gv_fault_adapter, rtl_view>();
  const auto result = c.run({.cycles = 10000, .fst_on_mismatch = fst});
  ASSERT_FALSE(result.passed());
  const auto& m = result.mismatches.front();
  EXPECT_EQ(m.port, "texel_data_u");
  ASSERT_EQ(m.values.size(), 3u);
  EXPECT_EQ(m.values[0].second, m.values[1].second);  // the cycle model and the netlist agree
  EXPECT_NE(m.values[0].second, m.values[2].second);  // the RTL does not
  EXPECT_TRUE(std::filesystem::exists(fst));
  std::printf("[ cosim    ] expected failure: %s", result.report().c_str());
}
