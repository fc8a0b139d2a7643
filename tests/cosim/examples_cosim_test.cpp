// Every example block in three views (cycle model, netlist interpreter, Verilated RTL) on
// random stimulus with back-pressure and on directed stimulus; and a broken emitter caught.
#include <gtest/gtest.h>

#include <filesystem>

#include "Vdivider_w16_n4_adapter.hpp"
#include "Vdivider_w8_n8_adapter.hpp"
#include "Vfifo_w16_d512_adapter.hpp"
#include "Vmac16_adapter.hpp"
#include "Vmac16_fault_adapter.hpp"
#include "Vuart_tx_c4_adapter.hpp"
#include "Vuart_tx_c4_fault_adapter.hpp"
#include "examples/divider.hpp"
#include "examples/fifo.hpp"
#include "examples/mac.hpp"
#include "examples/uart_tx.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor::examples;
using tailor::tb::block_cosim;
using tailor::tb::cosim_options;
using tailor::tb::rtl_view;
using hls::u128;

constexpr std::uint64_t random_cycles = 100000;

template <class D>
using fifo_16_512 = fifo<16, 512, D>;
template <class D>
using divider_16_4 = divider<16, 4, D>;
template <class D>
using divider_8_8 = divider<8, 8, D>;

template <class Cosim>
void expect_pass(const Cosim& c, const cosim_options& o, std::optional<tailor::tb::stimulus> s = std::nullopt,
                 tailor::tb::random_options r = {}) {
  const auto result = c.run(o, s, r);
  EXPECT_TRUE(result.passed()) << result.report();
  EXPECT_EQ(result.cycles, o.cycles);
  EXPECT_EQ(result.views, 3u);
  std::printf("[ cosim    ] %s\n", result.report().c_str());
}

}  // namespace

TEST(ExamplesCosim, UartTxRandom) {
  expect_pass(block_cosim<uart_tx>(4).with_rtl<Vuart_tx_c4_adapter, rtl_view>(), {.cycles = random_cycles});
}

TEST(ExamplesCosim, FifoRandomAndFillDrain) {
  const auto c = block_cosim<fifo_16_512>().with_rtl<Vfifo_w16_d512_adapter, rtl_view>();
  expect_pass(c, {.cycles = random_cycles}, std::nullopt, {.seed = 7, .valid_probability = 0.6, .ready_probability = 0.5});
  // Directed: fill to full (513 words), then drain, then both at once.
  const auto push_valid = c.input("push_valid"), push_data = c.input("push_data"), pop_ready = c.input("pop_ready");
  expect_pass(c, {.cycles = 3000}, [=](std::uint64_t t, std::vector<u128>& in, const std::vector<u128>&) {
    in[push_valid] = t < 1000 || t >= 2000;
    in[push_data] = t * 7919 % 65536;
    in[pop_ready] = t >= 1000 && t % 3 != 0;
  });
}

TEST(ExamplesCosim, MacRandom) {
  expect_pass(block_cosim<mac>().with_rtl<Vmac16_adapter, rtl_view>(), {.cycles = random_cycles});
}

TEST(ExamplesCosim, DividerRandomAndEdgeCases) {
  const auto c = block_cosim<divider_16_4>().with_rtl<Vdivider_w16_n4_adapter, rtl_view>();
  expect_pass(c, {.cycles = random_cycles});
  // Directed: divisors 0, 1 and all ones, the largest dividend, long stalls.
  expect_pass(c, {.cycles = 5000}, [](std::uint64_t t, std::vector<u128>& in, const std::vector<u128>&) {
    static const u128 divisors[] = {0, 1, 2, 0xffff, 0x8000, 3};
    in[0] = 1;
    in[1] = (t % 7 == 0) ? 0xffff : (t * 40503) % 65536;
    in[2] = divisors[t % 6];
    in[3] = (t / 50) % 3 != 0;
  });
  expect_pass(block_cosim<divider_8_8>().with_rtl<Vdivider_w8_n8_adapter, rtl_view>(), {.cycles = random_cycles});
}

TEST(ExamplesCosim, BrokenEmitterIsCaught) {
  // The RTL of mac16 emitted with its adder printed as a subtractor.
  const std::string fst = "mac16_fault.fst";
  std::filesystem::remove(fst);
  const auto c = block_cosim<mac>().with_rtl<Vmac16_fault_adapter, rtl_view>();
  const auto result = c.run({.cycles = 10000, .fst_on_mismatch = fst});
  ASSERT_FALSE(result.passed());
  const auto& m = result.mismatches.front();
  EXPECT_EQ(m.port, "acc");
  ASSERT_EQ(m.values.size(), 3u);
  EXPECT_EQ(m.values[0].second, m.values[1].second);  // the cycle model and the netlist agree
  EXPECT_NE(m.values[0].second, m.values[2].second);  // the RTL does not
  EXPECT_NE(result.report().find("cycle " + std::to_string(m.cycle) + ": port acc"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(fst));
  EXPECT_GT(std::filesystem::file_size(fst), 100u);
  std::printf("[ cosim    ] expected failure: %s", result.report().c_str());
}

TEST(ExamplesCosim, BrokenComparisonIsCaught) {
  // uart_tx emitted with its first equality printed as an inequality.
  const auto c = block_cosim<uart_tx>(4).with_rtl<Vuart_tx_c4_fault_adapter, rtl_view>();
  const auto result = c.run({.cycles = 10000});
  EXPECT_FALSE(result.passed());
}
