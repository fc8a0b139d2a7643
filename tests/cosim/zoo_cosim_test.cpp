// Every operator at odd widths (1 to 128 bits) in three views, and the small blocks.
#include <gtest/gtest.h>

#include "Vchooser_adapter.hpp"
#include "Vcounter_adapter.hpp"
#include "Vchained_pipelines_adapter.hpp"
#include "Vcounter_pair_adapter.hpp"
#include "Vkeyword_names_adapter.hpp"
#include "Vtwo_slices_adapter.hpp"
#include "Vmemories_adapter.hpp"
#include "Vscaler_adapter.hpp"
#include "Vzoo_s33_s31_adapter.hpp"
#include "Vzoo_s65_u40_adapter.hpp"
#include "Vzoo_s7_u9_adapter.hpp"
#include "Vzoo_u100_s127_adapter.hpp"
#include "Vzoo_u1_s3_adapter.hpp"
#include "Vzoo_u64_u64_adapter.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"
#include "tests/support/op_zoo.hpp"
#include "tests/support/small_blocks.hpp"

namespace {

using tailor::tb::block_cosim;
using tailor::tb::rtl_view;

template <int W1, bool S1, int W2, bool S2>
struct zoo {
  template <class D>
  using type = tailor::test::op_zoo<W1, S1, W2, S2, D>;
};

template <template <class> class B, class Adapter>
void expect_pass(std::uint64_t cycles = 20000) {
  const auto result = block_cosim<B>().template with_rtl<Adapter, rtl_view>().run({.cycles = cycles});
  EXPECT_TRUE(result.passed()) << result.report();
  EXPECT_EQ(result.views, 3u);
}

}  // namespace

TEST(ZooCosim, S7U9) { expect_pass<zoo<7, true, 9, false>::type, Vzoo_s7_u9_adapter>(); }
TEST(ZooCosim, U1S3) { expect_pass<zoo<1, false, 3, true>::type, Vzoo_u1_s3_adapter>(); }
TEST(ZooCosim, S33S31) { expect_pass<zoo<33, true, 31, true>::type, Vzoo_s33_s31_adapter>(); }
TEST(ZooCosim, U64U64) { expect_pass<zoo<64, false, 64, false>::type, Vzoo_u64_u64_adapter>(); }
TEST(ZooCosim, S65U40) { expect_pass<zoo<65, true, 40, false>::type, Vzoo_s65_u40_adapter>(); }
TEST(ZooCosim, U100S127) { expect_pass<zoo<100, false, 127, true>::type, Vzoo_u100_s127_adapter>(); }

TEST(SmallBlocksCosim, Counter) { expect_pass<tailor::test::counter, Vcounter_adapter>(); }
TEST(SmallBlocksCosim, Chooser) { expect_pass<tailor::test::chooser, Vchooser_adapter>(); }
TEST(SmallBlocksCosim, Scaler) { expect_pass<tailor::test::scaler, Vscaler_adapter>(); }
TEST(SmallBlocksCosim, Memories) { expect_pass<tailor::test::memories, Vmemories_adapter>(); }
TEST(SmallBlocksCosim, CounterPair) { expect_pass<tailor::test::counter_pair, Vcounter_pair_adapter>(); }
TEST(SmallBlocksCosim, ChildrenHandingItemsOn) {
  expect_pass<tailor::test::two_slices, Vtwo_slices_adapter>();
  expect_pass<tailor::test::chained_pipelines, Vchained_pipelines_adapter>();
}
// Keywords of SystemVerilog, C++ and Verilator as source names: the Verilog parses, and the
// Verilated model's members are the names the adapter uses.
TEST(SmallBlocksCosim, KeywordNames) { expect_pass<tailor::test::keyword_names, Vkeyword_names_adapter>(); }
