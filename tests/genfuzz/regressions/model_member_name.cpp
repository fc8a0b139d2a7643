// A random block for fuzzing the generator (genfuzz, seed 20001); written by tests/genfuzz/block_write.cpp.
// Features: children shared-child pipelines pipeline-when rams ram-write-first ram-undefined spram ram-access ram-contents ram-arrays array-ports array-regs fixed wide var-shift compare-128 typed-constants when read-back scope keyword-names model-member-names clashing-names odd-names unused-name
//
// Fixed bug (hls emitter names): a top-level port named like a member of the Verilated
// model class (here `trace`; also eval, eval_step, eval_end_step, name, hierName, modelName,
// threads, rootp, vlSymsp, contextp, traceConfig, prepareClone, atClone) became a data member
// of that class beside the member function, and the model's C++ did not compile.
// hls/verilog_names.cpp now reserves these names as it does keywords (`trace` becomes
// `trace_` in the Verilog, the model and the adapter). genfuzz class verilate. Feature tag:
// model-member-names.
#include "tests/genfuzz/entry.hpp"

namespace genfuzz_s20001 {

using namespace hls::literals;

template <class D>
struct top : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<5>> i0{this, "trace"};

  std::string module_name() const override { return "m3_sel1"; }

 protected:
  void behaviour() override {
  }
};

}  // namespace genfuzz_s20001

GENFUZZ_REGISTER(genfuzz_s20001::top, "reproducer")
