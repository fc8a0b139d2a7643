// What a generated random block's source needs: the hls headers, the type check of each
// value, and the registration of its top template with the genfuzz runner (runner.cpp).
#pragma once

#include <array>
#include <memory>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "hls/hls.hpp"
#include "tb/cosim.hpp"

namespace genfuzz {

using u128 = unsigned __int128;
constexpr u128 u128_of(std::uint64_t hi, std::uint64_t lo) { return (static_cast<u128>(hi) << 64) | lo; }

struct run_request {
  std::uint64_t cycles = 5000;
  std::uint64_t seed = 1;
  std::string fst;                // waveform of the RTL up to the first mismatch
  tailor::tb::view_factory rtl;  // the Verilated model (loaded from a plugin), or empty
  std::string bench;              // write a self-checking Verilog testbench of the run here
};

// One cycle as the cycle model saw it: rst at the clock edge, the inputs, the outputs.
struct vector_row {
  bool reset = false;
  std::vector<u128> inputs, outputs;
};

// A second cycle model beside the first that records every cycle (for the testbench).
class recording_view final : public tailor::tb::view {
 public:
  recording_view(std::unique_ptr<hls::block_base> b, std::shared_ptr<std::vector<vector_row>> rows)
      : inner_(std::move(b)), rows_(std::move(rows)) {
    rows_->clear();
    inputs_.assign(inner_.block().inputs().size(), 0);
  }
  std::string name() const override { return "recorded cycle model"; }
  void set_input(std::size_t i, u128 bits) override {
    inputs_[i] = bits;
    inner_.set_input(i, bits);
  }
  void eval() override { inner_.eval(); }
  u128 output(std::size_t i) const override { return inner_.output(i); }
  void clock(bool reset) override {
    vector_row r{reset, inputs_, {}};
    for (std::size_t i = 0; i < inner_.block().outputs().size(); ++i) r.outputs.push_back(inner_.output(i));
    rows_->push_back(std::move(r));
    inner_.clock(reset);
  }

 private:
  tailor::tb::value_view inner_;
  std::shared_ptr<std::vector<vector_row>> rows_;
  std::vector<u128> inputs_;
};

// The testbench: the design's top module driven with the recorded inputs, its outputs
// checked against the cycle model's in every cycle after reset (X bits are not compared).
void write_bench(const hls::net::design& d, const std::vector<vector_row>& rows, const std::string& dir);

// One top block: traced for emission, or run in every view on random stimulus.
struct entry {
  std::string name;
  hls::net::design (*trace)();
  tailor::tb::cosim_result (*run)(const run_request&);
};
void add_entry(entry e);

// Random stimulus biased towards the values that find bugs: extremes, small numbers,
// repeats (equal addresses, equal operands), and 1-bit inputs with a per-port probability.
tailor::tb::stimulus fuzz_stimulus(const std::vector<tailor::tb::port_info>& inputs, std::uint64_t seed);

template <template <class> class B>
hls::net::design trace_top() {
  return hls::trace<B>();
}

template <template <class> class B>
tailor::tb::cosim_result run_top(const run_request& r) {
  tailor::tb::block_cosim<B> c;
  if (r.rtl) c.with_view(r.rtl);
  auto rows = std::make_shared<std::vector<vector_row>>();
  if (!r.bench.empty()) {
    c.with_view([rows](const std::string&) {
      return std::make_unique<recording_view>(std::make_unique<B<hls::value_domain>>(), rows);
    });
  }
  auto result = c.run({.cycles = r.cycles, .reset_cycles = 2, .fst_on_mismatch = r.fst},
                      fuzz_stimulus(c.harness().inputs(), r.seed));
  if (!r.bench.empty()) write_bench(c.design(), *rows, r.bench);
  return result;
}

struct registrar {
  explicit registrar(entry e) { add_entry(std::move(e)); }
};

}  // namespace genfuzz

// The value's type is exactly the one the generator worked out (a disagreement is a
// compile error that names both).
#define GENFUZZ_IS(v, ...) \
  static_assert(std::is_same_v<std::remove_cv_t<decltype(v)>, __VA_ARGS__>, "genfuzz: the type of " #v " is not " #__VA_ARGS__)

#define GENFUZZ_REGISTER(B, NAME)                                                                   \
  namespace {                                                                                       \
  const ::genfuzz::registrar genfuzz_registration{                                                  \
      ::genfuzz::entry{NAME, &::genfuzz::trace_top<B>, &::genfuzz::run_top<B>}};                    \
  }
