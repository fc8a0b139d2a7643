// The texture sampler in three views (cycle model, netlist, Verilated RTL), every output every
// cycle: random and span-like sample streams with bubbles and back-pressure, a texture bank
// that answers each read the cycle after, invalidates while idle; every texel taken is the
// C-sim's sample_texel().
#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "Vtexture_sampler_bilinear_rgb555_adapter.hpp"
#include "Vtexture_sampler_small_rgba8888_adapter.hpp"
#include "raster/texture_sampler.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"
#include "tests/raster/texture_streams.hpp"

namespace {

using namespace tailor;
using raster::texel_format;
using V = hls::value_domain;
constexpr int I = 10, F = 8;

template <class D>
using shipped = raster::texture_sampler<texel_format::rgb555, I, F, 7, 3, D>;
template <class D>
using small_rgba = raster::texture_sampler<texel_format::rgba8888, I, F, 2, 2, D>;

// What the stimulus saw, shared with the test (the harness copies the stimulus).
struct tally {
  std::uint64_t taken = 0, wrong = 0, invalidates = 0;
};

// A stream of requests on `sample`, texels taken at random, the bank model, and an invalidate
// every 4000 cycles once the sampler is idle (its textures reloaded: new bank contents from then on).
template <texel_format Fmt, class Cosim>
tb::stimulus sampler_stimulus(const Cosim& c, test::request_list<I, F> requests, std::uint64_t seed, std::shared_ptr<tally> t,
                              bool anytime) {
  struct port_numbers {
    std::size_t valid, ready_out, texel_ready, invalidate, rdata, texel_valid, bank_read, bank_addr, idle;
    std::array<std::size_t, 4> texel;
    std::vector<std::size_t> data;  // the request's leaves in for_each_leaf order
  } n{c.input("sample_valid"), c.output("sample_ready"), c.input("texel_ready"), c.input("invalidate"), c.input("bank_rdata"),
      c.output("texel_valid"), c.output("bank_read"), c.output("bank_addr"), c.output("idle"),
      {c.output("texel_data_r"), c.output("texel_data_g"), c.output("texel_data_b"), c.output("texel_data_a")}, {}};
  auto probe = requests.front();
  hls::for_each_leaf(probe, [&](auto&, const std::string& suffix, const std::string&) { n.data.push_back(c.input("sample_data" + suffix)); });
  std::mt19937_64 setup(seed);
  auto banks = std::make_shared<std::array<std::vector<std::uint32_t>, 2>>();
  (*banks)[0] = test::random_bank(setup);
  (*banks)[1] = test::random_bank(setup);
  return [n, requests, banks, t, anytime, rng = std::mt19937_64(seed), next = std::size_t{0}, offered = false, ready = false,
          epoch = 0, reload_due = false, expected = std::vector<raster::rgba8<V>>{}, checked = std::size_t{0}](
             std::uint64_t cycle, std::vector<hls::u128>& in, const std::vector<hls::u128>& prev) mutable {
    const auto& bank = (*banks)[static_cast<std::size_t>(epoch)];
    if (cycle > 0) {
      if (offered && prev[n.ready_out]) {
        expected.push_back(raster::sample_texel<Fmt>(requests[next], test::bank_reader{&bank}));
        ++next;
        offered = false;
      }
      if (ready && prev[n.texel_valid]) {
        const auto& e = expected.at(checked++);
        const std::array<std::uint64_t, 4> want{e.r.to_uint64(), e.g.to_uint64(), e.b.to_uint64(), e.a.to_uint64()};
        for (int k = 0; k < 4; ++k) t->wrong += static_cast<std::uint64_t>(prev[n.texel[k]]) != want[k];
        ++t->taken;
      }
    }
    // Every 4000 cycles the textures are reloaded: no new samples until the sampler is idle,
    // then an invalidate.
    reload_due = reload_due || (cycle > 0 && cycle % 4000 == 0);
    const bool reload = reload_due && prev[n.idle] && !offered && checked == expected.size();
    // Or (anytime) an invalidate at any moment now and then, the bank unchanged.
    const bool invalidate = anytime ? rng() % 256 == 0 : reload;
    if (anytime && invalidate) ++t->invalidates;
    if (!anytime && reload) {
      epoch ^= 1;
      reload_due = false;
      ++t->invalidates;
    }
    in[n.invalidate] = invalidate;
    // The bank answers the read of the cycle before; between reads its data lines hold anything.
    const auto& now = (*banks)[static_cast<std::size_t>(epoch)];
    in[n.rdata] = cycle > 0 && prev[n.bank_read] ? now[static_cast<std::size_t>(prev[n.bank_addr])] : static_cast<std::uint32_t>(rng());
    offered = offered || ((anytime || !reload_due) && !invalidate && next < requests.size() && rng() % 10 < 7);
    in[n.valid] = offered;
    if (next < requests.size()) {
      auto r = requests[next];
      std::size_t k = 0;
      hls::for_each_leaf(r, [&](auto& leaf, const std::string&, const std::string&) { in[n.data[k++]] = leaf.to_bits(); });
    }
    ready = rng() % 10 < 6;
    in[n.texel_ready] = ready;
  };
}

template <texel_format Fmt, class Cosim>
void run(const Cosim& c, const test::request_list<I, F>& requests, std::uint64_t cycles, std::uint64_t seed, bool anytime = false) {
  auto t = std::make_shared<tally>();
  const auto r = c.run({.cycles = cycles}, sampler_stimulus<Fmt>(c, requests, seed, t, anytime));
  EXPECT_TRUE(r.passed()) << r.report();
  EXPECT_EQ(t->wrong, 0u);
  EXPECT_GT(t->taken, cycles / 20);
  EXPECT_GE(t->invalidates, cycles / 4000 - 1);
  std::printf("[ cosim    ] %s\n[ cosim    ] %llu texels taken, each the C-sim's; %llu invalidates\n", r.report().c_str(),
              static_cast<unsigned long long>(t->taken), static_cast<unsigned long long>(t->invalidates));
}

template <texel_format Fmt>
test::request_list<I, F> mixed_requests(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto textures = test::random_textures<Fmt>(rng, 8);
  auto spans = test::span_requests<I, F>(rng, textures, 1000);
  const auto scattered = test::random_requests<I, F>(rng, textures, 10000);
  spans.insert(spans.end(), scattered.begin(), scattered.end());
  return spans;
}

}  // namespace

TEST(GvTexture, ShippedSamplerInThreeViews) {
  const auto c = tb::block_cosim<shipped>().with_rtl<Vtexture_sampler_bilinear_rgb555_adapter, tb::rtl_view>();
  run<texel_format::rgb555>(c, mixed_requests<texel_format::rgb555>(1), 200000, 1);
}

TEST(GvTexture, SmallRgba8888SamplerInThreeViews) {
  const auto c = tb::block_cosim<small_rgba>().with_rtl<Vtexture_sampler_small_rgba8888_adapter, tb::rtl_view>();
  run<texel_format::rgba8888>(c, mixed_requests<texel_format::rgba8888>(2), 100000, 2);
}

TEST(GvTexture, ShippedSamplerInvalidatedAtAnyMoment) {
  const auto c = tb::block_cosim<shipped>().with_rtl<Vtexture_sampler_bilinear_rgb555_adapter, tb::rtl_view>();
  run<texel_format::rgb555>(c, mixed_requests<texel_format::rgb555>(3), 100000, 3, true);
}
