// A random block for fuzzing the generator (genfuzz, seed 10); written by tests/genfuzz/block_write.cpp.
// Features: children shared-child pipelines pipeline-when rams ram-write-first ram-undefined spram ram-access ram-contents ram-arrays array-ports array-regs fixed wide var-shift shift-by-width compare-128 typed-constants when read-back scope keyword-names clashing-names odd-names unused-name
//
// Fixed bug (hls cycle model, value domain): a parent (u0_idx) reused its results in a cycle's
// first pass, and its parent then changed its inputs, so it ran again in a second pass. Its own
// child (u1_a) had not run in that cycle; the second pass's begin_pass() cleared the child's
// outputs and the child then reused its results (state unchanged, same inputs), now zeros:
// y_data read 0 for 1 from then on. The netlist and the Verilated RTL agreed: genfuzz class
// mismatch-model. A child that has not run in a cycle is now left alone by begin_pass(), and
// its first run of the cycle decides whether it reuses its results (hls/block.hpp).
#include "tests/genfuzz/entry.hpp"

namespace genfuzz_s10 {

using namespace hls::literals;

template <class D>
struct b1 : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<sint<6>> i0{this, "q3"};
  hls::stream_out<uint<6>> s7{this, "q3"};
  hls::pipeline<D> p12{this, "a_b", 0};

  std::string module_name() const override { return "m1_output"; }

 protected:
  void behaviour() override {
    const sint<6> v0 = i0;
    const auto v2 = uint<1>{};
    GENFUZZ_IS(v2, uint<1>);
    const uint<1> v4 = s7.ready;
    auto pr12 = p12.run(v2, v4, [&](auto& pp) {
      const auto v12 = sint<95>{};
      GENFUZZ_IS(v12, sint<95>);
      const auto v13 = hls::xor_reduce(v0);
      GENFUZZ_IS(v13, uint<1>);
      const auto v21 = hls::resize<uint<13>, hls::quant::truncate, hls::overflow::wrap>(v13);
      GENFUZZ_IS(v21, uint<13>);
      return std::tuple{v21, v12};
    });
    const uint<1> v22 = pr12.valid;
    const uint<1> v23 = pr12.ready;
    const uint<13> v24 = std::get<0>(pr12.data);
    const sint<95> v25 = std::get<1>(pr12.data);
    s7.data = hls::saturate<uint<6>>(v24);
  }
};

template <class D>
struct b2 : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<sint<4>> s1{this, "struct"};
  hls::stream_out<uint<7>> s6{this, "while"};
  hls::instance<b1<D>> c23{this, "u1_a"};

  std::string module_name() const override { return "m2_program"; }

 protected:
  void behaviour() override {
    const auto v20 = uint<1>{};
    GENFUZZ_IS(v20, uint<1>);
    const auto v21 = !v20;
    GENFUZZ_IS(v21, uint<1>);
    c23.tick();
    const auto v29 = hls::resize<uint<1>, hls::quant::truncate, hls::overflow::wrap>(v21);
    GENFUZZ_IS(v29, uint<1>);
    c23->i0 = v29;
    const uint<6> v56 = c23->s7.data;
    s6.data = v56;
  }
};

template <class D>
struct top : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<sint<91>> s1{this, "end"};
  hls::stream_out<sint<5>> s6{this, "y"};
  hls::instance<b2<D>> c10{this, "u0_idx"};

  std::string module_name() const override { return "m3_a_very_long_name_that_goes_on_and_on_and_on_for_quite_a_while_indeed_more_than_eighty_characters"; }

 protected:
  void behaviour() override {
    const sint<91> v2 = s1.data;
    c10.tick();
    c10->s1.data = hls::wrap<sint<4>>(v2);
    const uint<7> v40 = c10->s6.data;
    s6.data = hls::wrap<sint<5>>(v40);
  }
};

}  // namespace genfuzz_s10

GENFUZZ_REGISTER(genfuzz_s10::top, "reproducer")
