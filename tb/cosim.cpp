// Co-simulation: lockstep views, port-by-port comparison, waveform replay on a mismatch.
#include "tb/cosim.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace tailor::tb {

namespace {

std::string hex(u128 v) {
  const auto hi = static_cast<std::uint64_t>(v >> 64);
  const auto lo = static_cast<std::uint64_t>(v);
  return hi ? fmt::format("0x{:x}{:016x}", hi, lo) : fmt::format("0x{:x}", lo);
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

cosim design_cosim(const hls::net::design& d, const std::function<std::unique_ptr<hls::block_base>()>& make_model) {
  cosim harness(ports_of(d.top().inputs), ports_of(d.top().outputs), d.top().name);
  harness.add_view([make_model](const std::string&) { return std::make_unique<value_view>(make_model()); });
  // The harness drives and reads ports by index: the model's must be the netlist's, in order.
  const auto model = make_model();
  const auto& ins = d.top().inputs;
  const auto& outs = d.top().outputs;
  bool same = model->inputs().size() == ins.size() && model->outputs().size() == outs.size();
  for (std::size_t i = 0; same && i < ins.size(); ++i) same = model->inputs()[i].name == ins[i].name;
  for (std::size_t i = 0; same && i < outs.size(); ++i) same = model->outputs()[i].name == outs[i].name;
  if (!same) throw std::logic_error("design_cosim: the cycle model and the netlist of " + d.top().name + " list different ports");
  harness.set_minimum_reset(reset_to_fill_pipelines(d));
  harness.add_view([d](const std::string&) { return std::make_unique<netlist_view>(d); });
  return harness;
}

stimulus random_stimulus(const std::vector<port_info>& inputs, const std::vector<port_info>& outputs,
                         random_options options) {
  const auto streams = find_streams(inputs, outputs);
  // Inputs that a stream drives; the rest get random bits.
  std::vector<bool> in_stream(inputs.size(), false);
  for (const auto& s : streams) {
    if (!s.into_block) {
      if (s.ready) in_stream[*s.ready] = true;
      continue;
    }
    in_stream[s.valid] = true;
    for (auto d : s.data) in_stream[d] = true;
  }
  return [inputs, streams, in_stream, options, rng = std::mt19937_64(options.seed)](
             std::uint64_t, std::vector<u128>& in, const std::vector<u128>& previous) mutable {
    std::bernoulli_distribution valid(options.valid_probability), ready(options.ready_probability);
    auto random_bits = [&](std::size_t i) { in[i] = ((static_cast<u128>(rng()) << 64) | rng()) & mask(inputs[i].width); };
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (!in_stream[i]) random_bits(i);
    }
    for (const auto& s : streams) {
      if (!s.into_block) {
        if (s.ready) in[*s.ready] = ready(rng);
        continue;
      }
      // A word offered last cycle and not taken (the block's ready was low) is offered again.
      if (in[s.valid] && s.ready && !previous[*s.ready]) continue;
      in[s.valid] = valid(rng);
      for (auto d : s.data) random_bits(d);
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

int cosim_exit_status(const cosim_result& result, const cosim_options& options) {
  std::printf("%s\n", result.report().c_str());
  if (result.views != 3) {
    std::fprintf(stderr, "cosim: %zu views ran, not the three (cycle model, netlist, Verilated RTL)\n", result.views);
    return 1;
  }
  if (result.passed() && result.cycles != options.cycles) {
    std::fprintf(stderr, "cosim: ran %llu of %llu cycles\n", static_cast<unsigned long long>(result.cycles),
                 static_cast<unsigned long long>(options.cycles));
    return 1;
  }
  return result.passed() ? 0 : 1;
}

}  // namespace tailor::tb
