// Co-simulation: lockstep views, port-by-port comparison, waveform replay on a mismatch.
#include "tb/cosim.hpp"

#include <fmt/format.h>

namespace tailor::tb {

namespace {

std::string hex(u128 v) {
  const auto hi = static_cast<std::uint64_t>(v >> 64);
  const auto lo = static_cast<std::uint64_t>(v);
  return hi ? fmt::format("0x{:x}{:016x}", hi, lo) : fmt::format("0x{:x}", lo);
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

u128 mask(int w) { return w >= 128 ? ~u128{0} : (u128{1} << w) - 1; }

}  // namespace

// Stages of every pipeline in the module and below it, each instance counted: pipelines
// may be chained (one child's output another's input), so the data registers of the last
// hold real data only once every stage before it, in any chain, has advanced.
int pipeline_stages_below(const hls::net::design& d, const hls::net::module& m) {
  int stages = 0;
  for (const auto& p : m.pipelines) stages += p.stages;
  for (const auto& inst : m.instances) {
    if (const auto* child = d.find(inst.module_name)) stages += pipeline_stages_below(d, *child);
  }
  return stages;
}

int reset_to_fill_pipelines(const hls::net::design& d) { return pipeline_stages_below(d, d.top()) + 1; }

std::vector<port_info> ports_of(const std::vector<hls::net::port>& ports) {
  std::vector<port_info> out;
  for (const auto& p : ports) out.push_back({p.name, p.width, p.is_signed});
  return out;
}

stimulus random_stimulus(const std::vector<port_info>& inputs, random_options options) {
  return [inputs, options, rng = std::mt19937_64(options.seed)](std::uint64_t, std::vector<u128>& in,
                                                                  const std::vector<u128>&) mutable {
    std::bernoulli_distribution valid(options.valid_probability), ready(options.ready_probability);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const auto& p = inputs[i];
      if (p.width == 1 && ends_with(p.name, "_valid")) in[i] = valid(rng);
      else if (p.width == 1 && ends_with(p.name, "_ready")) in[i] = ready(rng);
      else in[i] = ((static_cast<u128>(rng()) << 64) | rng()) & mask(p.width);
    }
  };
}

std::string cosim_result::report() const {
  std::string s = fmt::format("{} cycles, {} views, {:.0f} cycles/s", cycles, views, cycles_per_second());
  if (mismatches.empty()) return s + ", all outputs equal";
  s += fmt::format(", {} mismatch(es):\n", mismatches.size());
  for (const auto& m : mismatches) {
    s += fmt::format("  cycle {}: port {}:", m.cycle, m.port);
    for (const auto& [view, value] : m.values) s += fmt::format(" {}={}", view, hex(value));
    s += "\n";
  }
  if (!waveform.empty()) s += "  waveform of the RTL up to the first mismatch: " + waveform + "\n";
  return s;
}

cosim_result cosim::run_once(const cosim_options& options, stimulus stim, const std::string& fst,
                             std::uint64_t stop_after) const {
  std::vector<std::unique_ptr<view>> views;
  for (const auto& f : factories_) views.push_back(f(fst));
  cosim_result result;
  result.views = views.size();
  std::vector<u128> in(inputs_.size(), 0), previous(outputs_.size(), 0), reference(outputs_.size(), 0);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t cycle = 0;
  const auto reset_length = static_cast<std::uint64_t>(reset_cycles(options));
  for (; cycle < options.cycles && cycle <= stop_after; ++cycle) {
    const bool reset = cycle < reset_length;
    stim(cycle, in, previous);
    for (std::size_t i = 0; i < in.size(); ++i) in[i] &= mask(inputs_[i].width);
    for (auto& v : views) {
      for (std::size_t i = 0; i < in.size(); ++i) v->set_input(i, in[i]);
      v->eval();
    }
    for (std::size_t o = 0; o < outputs_.size(); ++o) {
      reference[o] = views[0]->output(o) & mask(outputs_[o].width);
      bool equal = true;
      for (std::size_t k = 1; k < views.size() && !reset; ++k)
        equal = equal && (views[k]->output(o) & mask(outputs_[o].width)) == reference[o];
      if (!equal && result.mismatches.size() < options.max_reported) {
        mismatch m{cycle, outputs_[o].name, {}};
        for (auto& v : views) m.values.emplace_back(v->name(), v->output(o) & mask(outputs_[o].width));
        result.mismatches.push_back(std::move(m));
      }
    }
    previous = reference;
    for (auto& v : views) v->clock(reset);
    if (!result.mismatches.empty() && stop_after == UINT64_MAX) break;
  }
  result.cycles = cycle;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

cosim_result cosim::run(const cosim_options& options, const stimulus& stim) const {
  cosim_result result = run_once(options, stim, "", UINT64_MAX);
  if (!result.passed() && !options.fst_on_mismatch.empty()) {
    // Replay from the start with the same stimulus, tracing, up to a few cycles past the mismatch.
    run_once(options, stim, options.fst_on_mismatch, result.mismatches.front().cycle + 2);
    result.waveform = options.fst_on_mismatch;
  }
  return result;
}

}  // namespace tailor::tb
