// The Verilated model of one random block as a co-simulation view, in a shared object that
// the runner loads at run time (so the block's C++ is compiled once, before its Verilog exists).
#include "Vgenfuzz_adapter.hpp"
#include "tb/rtl_view.hpp"

extern "C" tailor::tb::view* genfuzz_make_rtl_view(const char* fst) {
  return new tailor::tb::rtl_view<Vgenfuzz_adapter>(fst ? fst : "");
}
extern "C" std::size_t genfuzz_rtl_input_count() { return Vgenfuzz_adapter::input_count; }
extern "C" std::size_t genfuzz_rtl_output_count() { return Vgenfuzz_adapter::output_count; }
