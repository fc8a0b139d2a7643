// A random block for fuzzing the generator (genfuzz, seed 3); written by tests/genfuzz/block_write.cpp.
// Features: children shared-child pipelines pipeline-when rams ram-write-first ram-undefined spram ram-access ram-contents ram-arrays array-ports array-regs fixed wide var-shift compare-128 typed-constants when read-back scope keyword-names model-member-names clashing-names odd-names module-name-clash unused-name
//
// Worked-around bug (Verilator 5.006, not hls): its bit-op-tree optimisation computes
// `(|m[34:1]) | m[0]`, for m = r & 127'd1 and a signal r wider than 64 bits, as r[31:0] != 0,
// as if the mask were not there. The emitted Verilog was right (iverilog agreed with the
// cycle model and the netlist); the Verilated RTL alone differed: genfuzz class
// mismatch-rtl-verilator-only. The child's valid is saturate<uint<1>>(wrap<uint<35>>(r14 & 1))
// for a 127-bit r14. The tracer now narrows a part of a masked value to the AND of the parts
// (here the constant 0), which Verilator gets right. A six-line Verilog module shows the
// Verilator bug without Tailor (docs/verilog.md, "Verilator").
#include "tests/genfuzz/entry.hpp"

namespace genfuzz_s3 {

using namespace hls::literals;

template <class D>
struct b0 : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<4>> s3{this, "initial"};
  hls::stream_out<uint<7>> s10{this, "m_q"};
  hls::reg<sint<127>> r14{this, "rst", hls::sint<127>::from_bits(genfuzz::u128_of(0x0u, 0x0u))};

  std::string module_name() const override { return "tab\011here"; }

 protected:
  void behaviour() override {
    const uint<4> v4 = s3.data;
    const sint<127> v6 = r14;
    const auto v8 = hls::resize<uint<8>, hls::quant::truncate, hls::overflow::wrap>(v4);
    GENFUZZ_IS(v8, uint<8>);
    const auto v26 = uint<1>{};
    GENFUZZ_IS(v26, uint<1>);
    const auto v33 = v26 != 2_c;
    GENFUZZ_IS(v33, uint<1>);
    const auto v34 = v6 & v33;
    GENFUZZ_IS(v34, sint<127>);
    r14.next = v8;
    const auto v37 = hls::resize<uint<35>, hls::quant::truncate, hls::overflow::wrap>(v34);
    GENFUZZ_IS(v37, uint<35>);
    s10.valid = hls::saturate<uint<1>>(v37);
  }
};

template <class D>
struct top : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<sint<6>> s1{this, "q"};
  hls::stream_out<uint<5>> s6{this, "eval"};
  hls::instance<b0<D>> c14{this, "program"};

  std::string module_name() const override { return "stack"; }

 protected:
  void behaviour() override {
    const sint<6> v2 = s1.data;
    c14.tick();
    c14->s3.data = hls::wrap<uint<4>>(v2);
    const uint<1> v103 = c14->s10.valid;
    s6.valid = v103;
  }
};

}  // namespace genfuzz_s3

GENFUZZ_REGISTER(genfuzz_s3::top, "reproducer")
