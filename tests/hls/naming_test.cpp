// Names in the emitted Verilog: the naming report's rule and counts, named states, names of
// values shared by several users, the generator's warning for unnamed pipeline values, and
// hls::element (an index into an array) against the plain index in both domains.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "hls/hls.hpp"
#include "hls/interpreter.hpp"
#include "hls/verilog.hpp"
#include "hls/verilog_naming.hpp"

namespace {

using namespace hls::literals;

TEST(NamingReport, AnonymousNamesAreTheEmittersOwn) {
  using hls::net::is_anonymous_name;
  for (const char* anonymous : {"_mux_834", "_shr_var_873", "p10_mux58", "p1_mux1246", "shr_var873", "p2_add289_2", "_x"})
    EXPECT_TRUE(is_anonymous_name(anonymous)) << anonymous;
  for (const char* named : {"countdown", "p1_tx", "state_is_idle", "line_is_5", "mux", "add_one", "p3_digit_product_0",
                            "cycles_left_next", "mem_waddr", "p2", "add2x"})
    EXPECT_FALSE(is_anonymous_name(named)) << named;
}

TEST(NamingReport, CountsRegistersAndWiresButNotPortsNorTheLintSink) {
  const std::string text =
      "module m (\n  input  wire        clk,\n  output wire [3:0] y\n);\n"
      "  reg         [3:0]   count;\n  reg         [3:0]   p1_mux12;\n  reg  [7:0] mem [0:3];\n"
      "  wire                _eq_4 = count == 4'd1;\n  wire signed [4:0]   next_count = 5'd0;\n"
      "  wire                state_is_idle = 1'b0;\n  wire _unused = &{1'b0};\nendmodule\n"
      "module other ();\n  wire                _and_1 = 1'b0;\nendmodule\n";
  const auto figures = hls::net::count_names(text);
  ASSERT_EQ(figures.size(), 2u);
  EXPECT_EQ(figures[0].module, "m");
  EXPECT_EQ(figures[0].registers, 3);
  EXPECT_EQ(figures[0].named_registers, 2);
  EXPECT_EQ(figures[0].wires, 3);
  EXPECT_EQ(figures[0].named_wires, 2);
  EXPECT_EQ(figures[0].anonymous, (std::vector<std::string>{"p1_mux12", "_eq_4"}));
  EXPECT_FALSE(figures[0].meets_goal());  // an unnamed register
  EXPECT_EQ(figures[1].wires, 1);
  EXPECT_FALSE(figures[1].meets_goal());  // no wire of one named
}

// A state machine with named states, a shared state test and a shared test of a counter.
template <class D>
struct blinker : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  HLS_STATES(phase, off, rising, on, falling);
  hls::in<bit> go{this, "go"};
  hls::out<bit> lit{this, "lit"};
  hls::out<bit> busy{this, "busy"};
  hls::reg<uint<2>> state{this, "state", phase::off};
  hls::reg<uint<3>> ticks{this, "ticks", 0_c};
  std::string module_name() const override { return "blinker"; }
 protected:
  void behaviour() override {
    const bit last_tick = ticks == 7_c;
    ticks.next = hls::wrap<uint<3>>(ticks + 1_c);
    hls::when(state == phase::off, [&] {
      hls::when(go, [&] { state.next = phase::rising; });
    }).elsewhen(state == phase::rising, [&] {
      hls::when(last_tick, [&] { state.next = phase::on; });
    }).elsewhen(state == phase::on, [&] {
      hls::when(last_tick & !go, [&] { state.next = phase::falling; });
    }).otherwise([&] { hls::when(last_tick, [&] { state.next = phase::off; }); });
    lit = (state == phase::on) | (state == phase::falling);
    busy = (state != phase::off) & !last_tick;
  }
};

TEST(NamedStates, AreLocalparamsInTheVerilog) {
  const auto d = hls::trace<blinker>();
  const auto text = hls::net::emit_verilog(d).front().text;
  for (const char* line : {"localparam        [1:0]   OFF = 2'd0;", "localparam        [1:0]   RISING = 2'd1;",
                           "localparam        [1:0]   ON = 2'd2;", "localparam        [1:0]   FALLING = 2'd3;"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  EXPECT_NE(text.find("state_is_on = state == ON"), std::string::npos) << text;
  EXPECT_NE(text.find("ticks_is_7 = ticks == 3'd7"), std::string::npos) << text;
  // An elsewhen of another state needs no "and not the states before" (they exclude it).
  EXPECT_EQ(text.find("~state_is_off & state_is_rising"), std::string::npos) << text;
  for (const char* number : {"state == 2'd", "? 2'd", ": 2'd", "state <= 2'd"})
    EXPECT_EQ(text.find(number), std::string::npos) << "a state printed as a number:\n" << text;
  EXPECT_NE(text.find("state <= OFF;"), std::string::npos) << "the reset state by its name:\n" << text;
}

TEST(NamedStates, BehaveTheSameInBothDomains) {
  blinker<hls::value_domain> value;
  const auto design = hls::trace<blinker>();
  hls::net::interpreter traced(design);
  for (int cycle = 0; cycle < 200; ++cycle) {
    const bool go = (cycle / 13) % 2 == 0;
    value.go = hls::uint<1>(go ? 1 : 0);
    value.tick();
    traced.set_input(0, go ? 1 : 0);
    traced.eval();
    ASSERT_EQ(value.lit.to_bits(), traced.output(0)) << "cycle " << cycle;
    ASSERT_EQ(value.busy.to_bits(), traced.output(1)) << "cycle " << cycle;
    value.commit();
    traced.clock(false);
  }
  EXPECT_EQ(hls::state_name(blinker<hls::value_domain>::phase::falling), "falling");
}

// An unnamed value through a pipeline stage, or a named one.
template <class D>
struct delay_line : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  explicit delay_line(bool named = false) : named_(named) {}
  hls::in<uint<8>> a{this, "a"};
  hls::in<uint<8>> b{this, "b"};
  hls::out<uint<9>> y{this, "y"};
  hls::pipeline<D> pipe{this, "pipe", 1};
  std::string module_name() const override { return named_ ? "delay_named" : "delay_unnamed"; }
 protected:
  void behaviour() override {
    auto r = pipe.run(1_c, 1_c, [&](auto& p) {
      auto sum = a + b;
      if (named_) sum = hls::name(sum, "sum");
      p.stage();
      return sum;
    });
    y = r.data;
  }
 private:
  bool named_;
};

TEST(GeneratorWarnings, NameTheRegistersOfUnnamedValues) {
  const auto unnamed = hls::net::emit_verilog(hls::trace<delay_line>(false)).front();
  ASSERT_EQ(unnamed.warnings.size(), 1u);
  EXPECT_NE(unnamed.warnings[0].find("1 register without a source name (p1_add"), std::string::npos) << unnamed.warnings[0];
  const auto named = hls::net::emit_verilog(hls::trace<delay_line>(true)).front();
  EXPECT_TRUE(named.warnings.empty());
  EXPECT_NE(named.text.find("p1_sum"), std::string::npos);
}

// hls::element against arr[i] (arr[0] past the end), for several sizes and index widths.
template <int N, int W>
void expect_element_matches_index() {
  std::array<hls::uint<8>, N> values;
  for (int k = 0; k < N; ++k) values[static_cast<std::size_t>(k)] = hls::uint<8>(13 * k + 3);
  for (int i = 0; i < (1 << W); ++i) {
    const auto expected = i < N ? values[static_cast<std::size_t>(i)] : values[0];
    EXPECT_EQ(hls::element(values, hls::uint<W>(i)).to_bits(), expected.to_bits()) << N << " " << W << " " << i;
  }
}

template <class D>
struct indexer : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> index{this, "index"};
  hls::out<uint<8>> of5{this, "of5"};
  hls::out<uint<8>> of8{this, "of8"};
  hls::out<uint<8>> of16{this, "of16"};
  std::string module_name() const override { return "indexer"; }
 protected:
  void behaviour() override {
    auto table = [](auto n) {
      std::array<uint<8>, decltype(n)::value> t;
      for (std::size_t k = 0; k < t.size(); ++k) t[k] = uint<8>(static_cast<int>(13 * k + 3));
      return t;
    };
    of5 = hls::element(table(std::integral_constant<std::size_t, 5>{}), index);
    of8 = hls::element(table(std::integral_constant<std::size_t, 8>{}), hls::wrap<uint<3>>(index));
    of16 = hls::element(table(std::integral_constant<std::size_t, 16>{}), index);
  }
};

TEST(Element, IsTheIndexInTheValueDomain) {
  expect_element_matches_index<1, 1>();
  expect_element_matches_index<5, 3>();
  expect_element_matches_index<5, 4>();
  expect_element_matches_index<8, 2>();
  expect_element_matches_index<8, 3>();
  expect_element_matches_index<7, 5>();
}

TEST(Element, TracedTreeIsTheIndex) {
  const auto design = hls::trace<indexer>();
  hls::net::interpreter traced(design);
  for (int i = 0; i < 16; ++i) {
    traced.set_input(0, static_cast<hls::u128>(i));
    traced.eval();
    EXPECT_EQ(traced.output(0), static_cast<hls::u128>(i < 5 ? 13 * i + 3 : 3)) << i;
    EXPECT_EQ(traced.output(1), static_cast<hls::u128>(13 * (i % 8) + 3)) << i;
    EXPECT_EQ(traced.output(2), static_cast<hls::u128>(13 * i + 3)) << i;
  }
}

TEST(FaultInjection, ChangesTheNetlistThatIsEmitted) {
  const auto d = hls::trace<blinker>();
  const auto faulty = hls::net::with_fault(d, {hls::net::op::eq, hls::net::op::ne, hls::net::injected_fault::every_occurrence});
  int eq = 0, ne = 0, eq_after = 0, ne_after = 0;
  const auto live = hls::net::live_nodes(d.top());
  for (std::size_t i = 0; i < d.top().nodes.size(); ++i) {
    if (!live[i]) continue;
    eq += d.top().nodes[i].kind == hls::net::op::eq;
    ne += d.top().nodes[i].kind == hls::net::op::ne;
    eq_after += faulty.top().nodes[i].kind == hls::net::op::eq;
    ne_after += faulty.top().nodes[i].kind == hls::net::op::ne;
  }
  EXPECT_GT(eq, 0);
  EXPECT_EQ(eq_after, 0);
  EXPECT_EQ(ne_after, ne + eq);
}

}  // namespace
