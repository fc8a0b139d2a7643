// Block semantics in the value domain, and the same blocks traced and interpreted.
#include <gtest/gtest.h>

#include <random>

#include "hls/hls.hpp"
#include "hls/interpreter.hpp"
#include "hls/verilog.hpp"
#include "hls/verilog_names.hpp"
#include "tb/cosim.hpp"
#include "tests/support/small_blocks.hpp"

namespace {

using namespace tailor::test;
using hls::value_domain;

template <template <class> class B>
void expect_views_agree(std::uint64_t cycles = 20000) {
  const auto result = tailor::tb::block_cosim<B>().run({.cycles = cycles});
  EXPECT_TRUE(result.passed()) << result.report();
}

}  // namespace

TEST(Block, RegisterHoldsResetsAndLastAssignmentWins) {
  counter<value_domain> c;
  EXPECT_EQ(c.count.to_uint64(), 5u);  // the reset value before any cycle
  c.up = hls::uint<1>(1);
  c.down = hls::uint<1>(1);
  c.tick();
  c.commit();
  EXPECT_EQ(c.count.to_uint64(), 6u);  // up wins: it comes first in the chain
  c.up = hls::uint<1>(0);
  c.tick();
  c.commit();
  EXPECT_EQ(c.count.to_uint64(), 5u);
  c.down = hls::uint<1>(0);
  c.tick();
  c.commit();
  EXPECT_EQ(c.count.to_uint64(), 5u);  // hold
  c.tick();
  c.commit(true);
  EXPECT_EQ(c.count.to_uint64(), 5u);  // reset value
  for (int i = 0; i < 20; ++i) {
    c.up = hls::uint<1>(1);
    c.tick();
    c.commit();
  }
  EXPECT_EQ(c.count.to_uint64(), 15u);  // saturates
  c.tick();
  EXPECT_EQ(c.at_limit.to_uint64(), 1u);
}

TEST(Block, OutputsReadZeroWhenNotAssigned) {
  counter<value_domain> c;
  c.tick();
  EXPECT_EQ(c.at_limit.to_uint64(), 0u);  // count is 5: neither branch assigns it
}

TEST(Block, CountersAgreeInAllViews) { expect_views_agree<counter>(); }
TEST(Block, LocalVariablesInWhenAgreeInAllViews) { expect_views_agree<chooser>(); }
TEST(Block, PipelinesAgreeInAllViews) { expect_views_agree<scaler>(); }
TEST(Block, MemoriesAgreeInAllViewsWhenLegal) {
  // memories reads the SPRAM only when not writing it; random stimulus is legal.
  expect_views_agree<memories>();
}
TEST(Block, InstancesAgreeInAllViews) { expect_views_agree<counter_pair>(); }
TEST(Block, ChildrenHandingItemsOnAgreeInAllViews) {
  expect_views_agree<two_slices>();
  expect_views_agree<chained_pipelines>();
}

// The documented cycle model (set inputs, tick(), read outputs, commit()) driven by hand,
// not through the harness, on parents whose children hand items to each other: every output
// equals the netlist interpreter's in every cycle.
template <template <class> class B>
void expect_tick_matches_netlist(std::uint64_t cycles) {
  const auto design = hls::trace<B>();
  hls::net::interpreter netlist(design);
  B<value_domain> model;
  std::mt19937_64 rng(7);
  const int reset = tailor::tb::reset_to_fill_pipelines(design);
  for (std::uint64_t t = 0; t < cycles; ++t) {
    for (std::size_t i = 0; i < model.inputs().size(); ++i) {
      const auto bits = static_cast<hls::u128>(rng() % 4 != 0);  // valid and ready mostly high, data odd or even
      const auto value = model.inputs()[i].name.ends_with("_data") ? static_cast<hls::u128>(rng() & 0xff) : bits;
      model.inputs()[i].access->poke(value);
      netlist.set_input(i, value);
    }
    model.tick();
    netlist.eval();
    if (t >= static_cast<std::uint64_t>(reset)) {
      for (std::size_t o = 0; o < model.outputs().size(); ++o) {
        ASSERT_EQ(model.outputs()[o].access->peek(), netlist.output(o))
            << design.top().name << ": cycle " << t << ", output " << model.outputs()[o].name;
      }
    }
    const bool in_reset = t < static_cast<std::uint64_t>(reset);
    model.commit(in_reset);
    netlist.clock(in_reset);
  }
}

TEST(Block, TickIsTheCycleModelForEveryHierarchy) {
  expect_tick_matches_netlist<two_slices>(2000);
  expect_tick_matches_netlist<chained_pipelines>(2000);
  expect_tick_matches_netlist<counter_pair>(2000);
}

TEST(Block, AChildNotYetRunKeepsTheOutputsItReuses) {
  expect_tick_matches_netlist<rerun_parent>(200);
}

TEST(Block, AChildTakesTheInputsItsParentGaveLast) {
  expect_tick_matches_netlist<late_inputs>(2000);
}

TEST(Block, APipelineReadingAnotherOnesResultDelaysIt) {
  expect_tick_matches_netlist<pipelines_in_a_row>(2000);
  expect_views_agree<pipelines_in_a_row>();
}

TEST(Block, TickOfTwoSlicesIsReadyFromTheFirstCycle) {
  two_slices<value_domain> b;
  b.in.valid = hls::uint<1>(1);
  b.out.ready = hls::uint<1>(0);
  b.tick();
  EXPECT_EQ(b.in.ready.to_uint64(), 1u);  // both slices empty: the first takes an item
}

TEST(Block, LocalVariableSemantics) {
  chooser<value_domain> c;
  auto run = [&](int sel, int a, int b) {
    c.sel = hls::uint<2>(sel);
    c.a = hls::sint<8>(a);
    c.b = hls::sint<8>(b);
    c.tick();
    const auto y = c.y.to_int64();
    c.commit();
    return y;
  };
  EXPECT_EQ(run(0, 5, 7), 5);
  EXPECT_EQ(run(1, 5, 7), 7);
  EXPECT_EQ(run(2, 100, 100), 200);
  EXPECT_EQ(run(3, 5, 7), -5);
  EXPECT_EQ(run(3, -128, 7), 0);
}

TEST(Block, PipelineDelaysAndBalances) {
  scaler<value_domain> s;
  std::vector<std::uint64_t> seen;
  for (int t = 0; t < 6; ++t) {
    s.in.valid = hls::uint<1>(t < 3);
    s.in.data = hls::uint<8>(10 + t);
    s.gain = hls::uint<4>(3);
    s.out.ready = hls::uint<1>(1);
    s.tick();
    if (s.out.valid.to_uint64()) seen.push_back(s.out.data.to_uint64());
    s.commit();
  }
  // ((10*3)>>1) + 10 = 25, then 11 -> 27, 12 -> 30; two cycles after entry.
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{25, 27, 30}));
  const auto d = hls::trace<scaler>();
  int pipeline_regs = 0;
  for (const auto& r : d.top().regs) pipeline_regs += !r.has_reset;
  EXPECT_EQ(pipeline_regs, 4);  // p1_scaled, p1_in_data, p2_halved, p2_in_data
}

TEST(Block, RamReadDuringWriteRuleIsChecked) {
  memories<value_domain> m;
  m.addr = hls::uint<4>(3);
  m.data = hls::uint<8>(42);
  m.write = hls::uint<1>(1);
  m.tick();
  m.commit();  // writes bram[4] and spram[3]
  m.write = hls::uint<1>(0);
  m.addr = hls::uint<4>(4);
  m.tick();
  m.commit();
  m.tick();
  EXPECT_EQ(m.from_bram.to_uint64(), 42u);
  m.commit();
  m.addr = hls::uint<4>(3);
  m.tick();
  m.commit();
  m.tick();
  EXPECT_EQ(m.from_spram.to_uint64(), 42u);
}

namespace {
template <class D>
struct bad_spram : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<3>> addr{this, "addr"};
  hls::ram<uint<8>, 6> mem{this, "mem", hls::memory_kind::spram};
  hls::ram<uint<8>, 8> undefined_rdw{this, "undefined_rdw", hls::memory_kind::block_ram,
                                     hls::read_during_write::undefined};
  hls::out<uint<8>> q{this, "q"};
  std::string module_name() const override { return "bad_spram"; }
 protected:
  void behaviour() override {
    mem.read(addr);
    mem.write(addr, uint<8>(1));
    q = mem.q();
  }
};
template <class D>
struct bad_rdw : bad_spram<D> {
 protected:
  void behaviour() override {
    this->undefined_rdw.read(this->addr);
    this->undefined_rdw.write(this->addr, hls::uint<8, D>(7));
  }
};
template <class D>
struct bad_address : bad_spram<D> {
 protected:
  void behaviour() override { this->mem.read(this->addr); }
};
}  // namespace

TEST(Block, RamViolationsAreReportedWithTheirName) {
  bad_spram<value_domain> a;
  a.tick();
  try {
    a.commit();
    FAIL() << "expected a violation";
  } catch (const hls::rule_violation& e) {
    EXPECT_STREQ(e.what(), "hls::ram 'mem' (6 words): read and write in the same cycle on a single-port SPRAM");
  }
  bad_rdw<value_domain> b;
  b.addr = hls::uint<3>(5);
  b.tick();
  try {
    b.commit();
    FAIL() << "expected a violation";
  } catch (const hls::rule_violation& e) {
    EXPECT_STREQ(e.what(),
                 "hls::ram 'undefined_rdw' (8 words): read and write of address 5 in the same cycle (undefined for "
                 "this RAM)");
  }
  bad_address<value_domain> c;
  c.addr = hls::uint<3>(7);
  c.tick();
  try {
    c.commit();
    FAIL() << "expected a violation";
  } catch (const hls::rule_violation& e) {
    EXPECT_STREQ(e.what(), "hls::ram 'mem' (6 words): read of address 7");
  }
}

namespace {
template <class D>
struct impure_pipeline : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<8>> x{this, "x"};
  hls::reg<uint<8>> r{this, "r"};
  hls::pipeline<D> pipe{this, "p", 1};
  std::string module_name() const override { return "impure"; }
 protected:
  void behaviour() override {
    pipe.run(1_c, 1_c, [&](auto& p) {
      r.next = x;  // block state written from a body: an error
      p.stage();
      return +x;
    });
  }
};
template <class D>
struct miscounted_pipeline : impure_pipeline<D> {
 protected:
  void behaviour() override {
    this->pipe.run(hls::uint<1, D>(1_c), hls::uint<1, D>(1_c), [&](auto&) { return +this->x; });
  }
};
}  // namespace

TEST(Block, PipelineMisuseIsReported) {
  try {
    hls::trace<impure_pipeline>();
    FAIL() << "expected a trace error";
  } catch (const hls::net::trace_error& e) {
    EXPECT_NE(std::string(e.what()).find("pipeline body assigned a value born outside it"), std::string::npos);
  }
  miscounted_pipeline<value_domain> m;
  try {
    m.tick();
    FAIL() << "expected a stage count error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "hls::pipeline 'p': the body has 0 stage() calls but 1 stages were declared");
  }
}

namespace {
// Three lanes of one datapath in a pipeline: a value shared by the lanes, then each lane
// cut by its own stage(), then a stage for all. Variants misuse lanes(): 1, the last lane
// cuts once more; 2, lane 1 reads lane 0's value of the stage after its own.
template <class D>
struct lane_scaler : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<std::array<uint<8>, 3>> in{this, "in"};
  hls::stream_out<std::array<uint<12>, 3>> out{this, "out"};
  hls::in<uint<4>> gain{this, "gain"};
  hls::pipeline<D> pipe{this, "scale", 3};
  int variant;
  explicit lane_scaler(int v = 0) : variant(v) {}
  std::string module_name() const override { return "lane_scaler"; }
 protected:
  void behaviour() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) {
      const auto g = hls::name(gain + 1_c, "g");
      p.stage();
      std::array<uint<12>, 3> y;
      p.lanes(3, [&](int i, auto& lane) {
        const hls::scope s{"lane", i};
        const auto data = static_cast<const std::array<uint<8>, 3>&>(in.data)[static_cast<std::size_t>(i)];
        auto scaled = hls::name(data * g, "scaled");
        if (variant == 2 && i == 1) scaled = hls::name(hls::wrap<uint<13>>(scaled + y[0]), "mixed");
        lane.stage();
        y[static_cast<std::size_t>(i)] = hls::name(hls::wrap<uint<12>>((scaled >> 1) + data), "y");
        if (variant == 1 && i == 2) lane.stage();
      });
      p.stage();
      return y;
    });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
  }
};
}  // namespace

TEST(Block, PipelineLanesAgreeInAllViewsAndCutEachLane) {
  const auto result = tailor::tb::block_cosim<lane_scaler>(0).run({.cycles = 20000});
  EXPECT_TRUE(result.passed()) << result.report();
  // Each lane's product is registered at its own cut (stage 2), its sum at the last (stage 3).
  const auto verilog = hls::net::emit_verilog(hls::trace<lane_scaler>(0)).front().text;
  for (const char* reg : {"p1_g;", "p2_lane0_scaled;", "p2_lane1_scaled;", "p2_lane2_scaled;", "p3_lane2_y;"}) {
    EXPECT_NE(verilog.find(reg), std::string::npos) << reg;
  }
  EXPECT_EQ(verilog.find("p3_lane0_scaled"), std::string::npos);  // not carried past its own cut
}

TEST(Block, PipelineLanesMisuseIsReported) {
  lane_scaler<value_domain> miscounted(1);
  try {
    miscounted.tick();
    FAIL() << "expected a lane count error";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "hls::pipeline 'scale': lane 2 has 2 stage() calls, lane 0 1");
  }
  try {
    hls::trace<lane_scaler>(2);
    FAIL() << "expected a trace error";
  } catch (const hls::net::trace_error& e) {
    EXPECT_STREQ(e.what(), "hls: a pipeline lane at stage 1 read 'lane0_y' of stage 2 (lanes must be independent)");
  }
}

namespace {

// Two different children whose module names meet after escaping (`a.b` and `a_b`).
template <class D>
struct dotted_name : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> a{this, "a"};
  hls::out<uint<4>> y{this, "y"};
  std::string module_name() const override { return "a.b"; }
 protected:
  void behaviour() override { y = a; }
};
template <class D>
struct underscored_name : dotted_name<D> {
  std::string module_name() const override { return "a_b"; }
 protected:
  void behaviour() override { this->y = ~this->a; }
};
template <class D>
struct clashing_modules : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> a{this, "a"};
  hls::out<uint<4>> y{this, "y"};
  hls::instance<dotted_name<D>> first{this, "first"};
  hls::instance<underscored_name<D>> second{this, "second"};
  std::string module_name() const override { return "clashing_modules"; }
 protected:
  void behaviour() override {
    first->a = a;
    first.tick();
    second->a = first->y;
    second.tick();
    y = second->y;
  }
};

}  // namespace

// Both children were emitted as module a_b (genfuzz feature module-name-clash).
TEST(Block, ModulesWhoseNamesMeetAfterEscapingGetDistinctNames) {
  const auto d = hls::trace<clashing_modules>();
  ASSERT_EQ(d.modules.size(), 3u);
  EXPECT_EQ(hls::net::verilog_module_name(d.modules[0]), "a_b");
  EXPECT_EQ(hls::net::verilog_module_name(d.modules[1]), "a_b_2");
  EXPECT_EQ(d.top().instances[1].module_name, d.modules[1].name);
}

TEST(Block, IdenticalChildrenShareOneModule) {
  const auto d = hls::trace<counter_pair>();
  ASSERT_EQ(d.modules.size(), 2u);
  EXPECT_EQ(d.modules[0].name, "counter");
  EXPECT_EQ(d.top().instances.size(), 2u);
  EXPECT_EQ(d.top().instances[0].module_name, "counter");
  EXPECT_EQ(d.top().instances[1].module_name, "counter");
}

TEST(Block, NamesAndScopesReachTheNetlist) {
  const auto d = hls::trace<chooser>();
  bool found = false;
  for (const auto& n : d.top().nodes) found = found || n.name == "pick_sum";
  EXPECT_TRUE(found) << hls::net::to_text(d);
}
