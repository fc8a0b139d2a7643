// The callback that GCC's -fsanitize-coverage=trace-pc puts in every basic block of the code
// under fuzzing: a map of hashed edges that guides the fuzz engine (fuzz_engine.cpp).
#include "tests/fuzz/coverage.hpp"

#include <cstring>

// The start of the executable's image: program counters are taken relative to it, so that
// the map (and so the corpus the engine keeps) is the same from run to run under ASLR.
extern "C" char __executable_start;

namespace tailor::fuzz {

std::uint8_t edge_counts[edge_map_size];

namespace {
std::uintptr_t previous = 0;
}

void reset_edges() {
  std::memset(edge_counts, 0, sizeof edge_counts);
  previous = 0;
}

}  // namespace tailor::fuzz

// Called from instrumented code only; not instrumented itself (no coverage flag on this file)
// and not sanitized, since it runs in every block and touches nothing but the map.
extern "C" __attribute__((no_sanitize_address, no_sanitize_undefined)) void __sanitizer_cov_trace_pc() {
  using namespace tailor::fuzz;
  const auto pc = reinterpret_cast<std::uintptr_t>(__builtin_return_address(0)) -
                  reinterpret_cast<std::uintptr_t>(&__executable_start);
  const std::uintptr_t here = (pc * 0x9e3779b97f4a7c15ull) >> 48;
  // An edge is (previous block, this block); the shift tells A->B from B->A.
  ++edge_counts[(here ^ previous) & (edge_map_size - 1)];
  previous = here >> 1;
}
