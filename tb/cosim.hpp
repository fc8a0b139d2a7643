// The co-simulation harness: several views of one block on the same stimulus, every
// output compared every cycle; on a mismatch it reports cycle, port and values, and
// replays the run with an FST waveform of the RTL.
//
//   auto result = tailor::tb::block_cosim<my_block>()
//                     .with_rtl<Vmy_block_adapter>()
//                     .run({.cycles = 100000, .fst_on_mismatch = "my_block.fst"});
//   EXPECT_TRUE(result.passed()) << result.report();
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>
#include <string_view>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "hls/trace.hpp"
#include "tb/port_index.hpp"
#include "tb/streams.hpp"
#include "tb/view.hpp"

namespace tailor::tb {

// Sets every input for a cycle; `previous` holds the cycle model's outputs of the cycle before.
// Inputs keep the values the stimulus gave them the cycle before until it sets them again.
// Indices follow the block's input and output ports in declaration order, which interleaves
// stream directions: look them up by name (block_cosim::input, output).
using stimulus = std::function<void(std::uint64_t cycle, std::vector<u128>& inputs, const std::vector<u128>& previous)>;

// Random bits on every input, and every stream (tb/streams.hpp) driven as a stream: into the
// block, valid is high with valid_probability and valid and data hold until the block takes
// the word (valid and ready high in the same cycle); out of it, ready is high with
// ready_probability (bubbles and back-pressure).
struct random_options {
  std::uint64_t seed = 1;
  double valid_probability = 0.7;
  double ready_probability = 0.7;
};
stimulus random_stimulus(const std::vector<port_info>& inputs, const std::vector<port_info>& outputs,
                         random_options options = {});

using view_factory = std::function<std::unique_ptr<view>(const std::string& fst_path)>;

// Outputs are compared from the first cycle after reset. Reset lasts at least reset_cycles,
// and at least reset_to_fill_pipelines(): pipeline data registers have no reset and hold
// real data only once every stage before them has advanced (they advance during reset).
struct cosim_options {
  std::uint64_t cycles = 100000;
  int reset_cycles = 2;
  std::string fst_on_mismatch;  // where to write the waveform of the first mismatch; empty: none
  std::size_t max_reported = 8;
};

struct mismatch {
  std::uint64_t cycle = 0;
  std::string port;
  std::vector<std::pair<std::string, u128>> values;  // view name, value
};

struct cosim_result {
  std::uint64_t cycles = 0;
  std::vector<mismatch> mismatches;
  std::string waveform;
  double seconds = 0;
  std::size_t views = 0;
  bool passed() const { return mismatches.empty(); }
  double cycles_per_second() const { return seconds > 0 ? static_cast<double>(cycles) / seconds : 0; }
  std::string report() const;
};

// Prints the result; an exit status that is 0 only when three views ran every cycle of the
// options and agreed on every output.
int cosim_exit_status(const cosim_result& result, const cosim_options& options);

class cosim {
 public:
  cosim(std::vector<port_info> inputs, std::vector<port_info> outputs, std::string block = "the block")
      : inputs_(std::move(inputs)), outputs_(std::move(outputs)), block_(std::move(block)) {}
  void add_view(view_factory f) { factories_.push_back(std::move(f)); }
  void set_minimum_reset(int cycles) { minimum_reset_ = cycles; }
  int reset_cycles(const cosim_options& o) const { return std::max(o.reset_cycles, minimum_reset_); }
  const std::vector<port_info>& inputs() const { return inputs_; }
  const std::vector<port_info>& outputs() const { return outputs_; }
  // Port indices by name; std::invalid_argument names the block and the port when it has none.
  std::size_t input(std::string_view name) const { return port_index(inputs_, name, block_, "input"); }
  std::size_t output(std::string_view name) const { return port_index(outputs_, name, block_, "output"); }
  std::vector<stream> streams() const { return find_streams(inputs_, outputs_); }
  cosim_result run(const cosim_options& options, const stimulus& stim) const;

 private:
  cosim_result run_once(const cosim_options& options, stimulus stim, const std::string& fst,
                        std::uint64_t stop_after) const;
  std::vector<port_info> inputs_, outputs_;
  std::string block_;
  std::vector<view_factory> factories_;
  int minimum_reset_ = 0;
};

// Cycles of reset that fill every pipeline of the design, chained or not: all their stages
// (each instance counted) plus one.
int reset_to_fill_pipelines(const hls::net::design& d);

std::vector<port_info> ports_of(const std::vector<hls::net::port>& ports);

// A design's co-simulation: its cycle model (made by `make_model`, whose ports must be the
// netlist's, in order) and its netlist, each a view; the RTL is added after (cosim::add_view).
// block_cosim builds one from a block's template; a top compiled once elsewhere
// (raster/tops.hpp) passes its netlist and its model's maker.
cosim design_cosim(const hls::net::design& d, const std::function<std::unique_ptr<hls::block_base>()>& make_model);

// Adds the Verilated model of d (an RtlView<Adapter>, tb/rtl_view.hpp) to c, once its port
// counts are checked against the netlist's.
template <class Adapter, template <class> class RtlView>
void add_rtl_view(cosim& c, const hls::net::design& d) {
  static_assert(Adapter::input_count > 0 || Adapter::output_count > 0);
  if (Adapter::input_count != d.top().inputs.size() || Adapter::output_count != d.top().outputs.size()) {
    throw std::logic_error(fmt::format("block_cosim: the RTL adapter has {} inputs and {} outputs, block '{}' {} and {}",
                                       Adapter::input_count, Adapter::output_count, d.top().name, d.top().inputs.size(),
                                       d.top().outputs.size()));
  }
  c.add_view([](const std::string& fst) { return std::make_unique<RtlView<Adapter>>(fst); });
}

// A block's cycle model and netlist, and optionally its Verilated RTL, ready to run.
template <template <class> class B>
class block_cosim {
 public:
  template <class... Args>
  explicit block_cosim(const Args&... args)
      : design_(hls::trace<B>(args...)),
        harness_(design_cosim(design_, [args...]() -> std::unique_ptr<hls::block_base> {
          return std::make_unique<B<hls::value_domain>>(args...);
        })) {}

  // Adds the Verilated model (an rtl_view<Adapter>); include tb/rtl_view.hpp first.
  template <class Adapter, template <class> class RtlView>
  block_cosim& with_rtl() {
    add_rtl_view<Adapter, RtlView>(harness_, design_);
    return *this;
  }
  block_cosim& with_view(view_factory f) {
    harness_.add_view(std::move(f));
    return *this;
  }

  cosim_result run(const cosim_options& options, std::optional<stimulus> stim = std::nullopt,
                   random_options random = {}) const {
    return harness_.run(options, stim ? *stim : random_stimulus(harness_.inputs(), harness_.outputs(), random));
  }
  std::size_t input(std::string_view name) const { return harness_.input(name); }
  std::size_t output(std::string_view name) const { return harness_.output(name); }
  const hls::net::design& design() const { return design_; }
  const cosim& harness() const { return harness_; }

 private:
  hls::net::design design_;
  cosim harness_;
};

}  // namespace tailor::tb
