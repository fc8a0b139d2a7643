// The netlist as data: sharing of equal nodes, constant folding, text form, metrics.
#include <gtest/gtest.h>

#include "hls/hls.hpp"
#include "hls/metrics.hpp"
#include "tests/support/small_blocks.hpp"

namespace {

using T8 = hls::uint<8, hls::traced_domain>;
using namespace hls::literals;

struct traced_inputs {
  hls::net::module m;
  hls::net::builder b{m};
  T8 x = T8::from_node(b.source(hls::net::op::input, 8, false, 0, 0, "x"));
  T8 y = T8::from_node(b.source(hls::net::op::input, 8, false, 0, 0, "y"));
};

}  // namespace

TEST(Netlist, EqualExpressionsShareANode) {
  traced_inputs t;
  const auto a = t.x + t.y;
  const auto b = t.x + t.y;
  EXPECT_EQ(a.node(), b.node());
  const auto c = t.y + t.x;  // operands in another order: another node
  EXPECT_NE(a.node(), c.node());
}

TEST(Netlist, ConstantsFold) {
  traced_inputs t;
  const std::size_t before = t.m.nodes.size();
  const auto k = hls::uint<8, hls::traced_domain>(3_c) * hls::uint<8, hls::traced_domain>(5_c) + 1_c;
  const auto& n = t.m.nodes[k.node()];
  EXPECT_EQ(n.kind, hls::net::op::constant);
  EXPECT_EQ(static_cast<int>(n.value), 16);
  for (std::size_t i = before; i < t.m.nodes.size(); ++i) {
    EXPECT_EQ(t.m.nodes[i].kind, hls::net::op::constant) << "node " << i << " is not folded";
  }
}

TEST(Netlist, IdentitiesSimplify) {
  traced_inputs t;
  EXPECT_EQ((t.x & hls::uint<8>(255)).node(), t.b.resize(t.x.node(), 8, false));
  EXPECT_EQ((t.x | 0_c).node(), t.x.node());
  EXPECT_EQ((t.x ^ hls::uint<8>(0)).node(), t.x.node());
  EXPECT_EQ((t.x << 0).node(), t.x.node());
  EXPECT_EQ(hls::select(hls::uint<1>(1), t.x, t.y).node(), t.x.node());
  EXPECT_EQ(hls::select(t.x == t.y, t.x, t.x).node(), t.x.node());
}

// Found by genfuzz: Verilator 5.006 miscomputes `(|m[34:1]) | m[0]` for m = r & 127'd1; the
// tracer narrows a part of a masked value to the AND of the parts, which it gets right.
TEST(Netlist, APartOfAMaskedValueIsTheMaskOfThePart) {
  using T127 = hls::uint<127, hls::traced_domain>;
  hls::net::module m;
  hls::net::builder b{m};
  const auto r = T127::from_node(b.source(hls::net::op::input, 127, false, 0, 0, "r"));
  const auto masked = r & (T127(1_c) | (T127(1_c) << 33));
  const auto low = hls::bits<34, 1>(masked);  // the mask's bit 33 only
  const auto& n = m.nodes[low.node()];
  ASSERT_EQ(n.kind, hls::net::op::bit_and);
  EXPECT_EQ(n.width, 34);
  const auto& part = m.nodes[n.in[0]];
  EXPECT_EQ(part.kind, hls::net::op::slice);
  EXPECT_EQ(part.in[0], r.node());
  EXPECT_EQ(m.nodes[n.in[1]].kind, hls::net::op::constant);
  EXPECT_EQ(m.nodes[n.in[1]].value, hls::u128{1} << 32);
  // A part the mask clears is the constant 0; a truncation is narrowed too.
  const auto cleared = hls::bits<32, 1>(masked);
  EXPECT_EQ(m.nodes[cleared.node()].kind, hls::net::op::constant);
  const auto& low35 = m.nodes[hls::wrap<hls::uint<35, hls::traced_domain>>(masked).node()];
  EXPECT_EQ(low35.kind, hls::net::op::bit_and);
  EXPECT_EQ(low35.width, 35);
}

// Comparisons the operands' ranges decide are constants, so the Verilog has none for Verilator
// to fold and warn about (UNSIGNED, CMPCONST fail -Wall; found by genfuzz: x != x, then
// {0, that} <= q).
TEST(Netlist, ComparisonsAndShiftsDecidedByRangesFold) {
  traced_inputs t;
  auto value = [&](const auto& v) {
    const auto& n = t.m.nodes[v.node()];
    return n.kind == hls::net::op::constant ? static_cast<int>(n.value) : -1;
  };
  EXPECT_EQ(value(t.x < 0_c), 0);
  EXPECT_EQ(value(t.x >= 0_c), 1);
  EXPECT_EQ(value(t.x <= 255_c), 1);
  EXPECT_EQ(value(t.x > 255_c), 0);
  EXPECT_EQ(value(t.x < 300_c), 1);  // x extended to 9 bits against a constant beyond its range
  EXPECT_EQ(value(t.x == 300_c), 0);
  EXPECT_EQ(value(t.x != 256_c), 1);
  EXPECT_EQ(value(t.x != t.x), 0);
  EXPECT_EQ(value(t.x <= t.x), 1);
  EXPECT_EQ(value(t.x ^ t.x), 0);
  EXPECT_EQ(value(t.x - t.x), 0);
  const auto s = hls::as_signed(t.y);  // sint<8>: -128..127
  EXPECT_EQ(value(s < -128_c), 0);
  EXPECT_EQ(value(s >= -128_c), 1);
  EXPECT_EQ(value(s > 127_c), 0);
  EXPECT_EQ(value(s < 200_c), 1);
  // Shifts by the width or more, and x against ~x, are constants too (Verilator folds them,
  // and a comparison with the result warns; found by genfuzz: ^(b << 1) <= e for a bit b).
  EXPECT_EQ(value(t.x << 8), 0);
  EXPECT_EQ(value(t.x >> 9), 0);
  EXPECT_EQ(value(t.x & ~t.x), 0);
  EXPECT_EQ(value(t.x | ~t.x), 255);
  EXPECT_EQ(value(t.x ^ ~t.x), 255);
  const auto& sign_fill = t.m.nodes[(s >> 8).node()];  // an arithmetic shift: the sign bits
  EXPECT_EQ(sign_fill.kind, hls::net::op::shr);
  EXPECT_EQ(sign_fill.param, 7);
  // A variable shift of 0, or by 0, is its operand (Verilator folds 0 << n, and a comparison
  // with it warns; found by genfuzz).
  using T3 = hls::uint<3, hls::traced_domain>;
  EXPECT_EQ(value(T8(0_c) << t.y), 0);
  EXPECT_EQ(value(T8(0_c) >> t.y), 0);
  EXPECT_EQ((t.x << T3(0_c)).node(), t.x.node());
  EXPECT_EQ((t.x >> T3(0_c)).node(), t.x.node());
  EXPECT_EQ(t.m.nodes[(t.x << T3(1_c)).node()].kind, hls::net::op::shl_var);
  // Comparisons the ranges do not decide stay.
  EXPECT_EQ(value(t.x < 255_c), -1);
  EXPECT_EQ(value(t.x == 0_c), -1);
  EXPECT_EQ(value(s < 0_c), -1);
  EXPECT_EQ(value(t.x < t.y), -1);
}

TEST(Netlist, TextForm) {
  const auto d = hls::trace<tailor::test::counter>();
  const std::string text = hls::net::to_text(d);
  EXPECT_NE(text.find("module counter"), std::string::npos);
  EXPECT_NE(text.find("input up : u1"), std::string::npos);
  EXPECT_NE(text.find("reg[0] count : u4"), std::string::npos);
  EXPECT_NE(text.find("init=0x5"), std::string::npos);
  EXPECT_NE(text.find("output value : u4"), std::string::npos);
}

TEST(Netlist, Metrics) {
  const auto d = hls::trace<tailor::test::scaler>();
  const auto m = hls::net::measure(d);
  ASSERT_EQ(m.modules.size(), 1u);
  EXPECT_EQ(m.modules[0].nodes_by_op.at("mul"), 1);
  // Registers: two valid bits, p1_scaled (12), p1_in_data (8), p2_halved (12), p2_in_data (8).
  EXPECT_EQ(m.modules[0].register_bits, 2 + 12 + 8 + 12 + 8);
  EXPECT_EQ(m.modules[0].pipeline_register_bits, 40);
  EXPECT_GE(m.longest_path, 3);  // the multiplier
  const auto mem = hls::net::measure(hls::trace<tailor::test::memories>());
  EXPECT_EQ(mem.total_memory_bits, 2 * 16 * 8);
  const auto pair = hls::net::measure(hls::trace<tailor::test::counter_pair>());
  EXPECT_EQ(pair.total_register_bits, 8);  // two counters of 4 bits
}
