// A random block for fuzzing the generator (genfuzz, seed 1); written by tests/genfuzz/block_write.cpp.
// Features: children shared-child pipelines pipeline-when rams ram-write-first ram-undefined spram ram-access ram-contents ram-arrays array-ports array-regs fixed wide var-shift compare-128 typed-constants when read-back scope keyword-names model-member-names clashing-names odd-names module-name-clash unused-name
//
// Fixed bug (hls tracer): two pipelines in one module shared pipeline id 0, because
// hls::pipeline::bind() took its id from module().pipelines.size() and pipelines were only
// added to that list in run(). p13's body reads p14's registered result (stage 1 of "pipeline
// 0"); the builder took it for stage 1 of p13 and did not delay it, so p13's result left one
// cycle early. The netlist and the Verilated RTL agreed with each other; the cycle model (which
// is right) did not: genfuzz class mismatch-model. Now each pipeline binds with an id of its
// own (builder::new_pipeline_id). Feature tag: pipeline-chain.
#include "tests/genfuzz/entry.hpp"

namespace genfuzz_s1 {

using namespace hls::literals;

template <class D>
struct top : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<sint<4>> s3{this, "q_"};
  hls::stream_out<uint<4>> s8{this, "o0"};
  hls::pipeline<D> p13{this, "n_9lives", 1};
  hls::pipeline<D> p14{this, "compl", 1};

  std::string module_name() const override { return "_x"; }

 protected:
  void behaviour() override {
    const uint<1> v3 = s3.valid;
    const uint<1> v5 = s8.ready;
    auto pr14 = p14.run(v5, v5, [&](auto& pp) {
      pp.stage();
      const auto v22 = ufixed<8, 19>{};
      GENFUZZ_IS(v22, ufixed<8, 19>);
      return std::tuple{v3, v22};
    });
    const uint<1> v23 = pr14.valid;
    const uint<1> v24 = pr14.ready;
    const uint<1> v25 = std::get<0>(pr14.data);
    const ufixed<8, 19> v26 = std::get<1>(pr14.data);
    auto pr13 = p13.run(v3, v5, [&](auto& pp) {
      const auto v28 = hls::resize<uint<1>, hls::quant::truncate, hls::overflow::wrap>(v25);
      GENFUZZ_IS(v28, uint<1>);
      pp.stage();
      return v28;
    });
    const uint<1> v30 = pr13.valid;
    const uint<1> v31 = pr13.ready;
    const uint<1> v32 = pr13.data;
    s8.data = v32;
  }
};

}  // namespace genfuzz_s1

GENFUZZ_REGISTER(genfuzz_s1::top, "reproducer")
