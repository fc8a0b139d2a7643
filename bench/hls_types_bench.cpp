// Speed of the bit-accurate types against the same loops on native int64_t: an 18x18
// multiply-accumulate into 48 bits, and a fixed-point interpolation (a Gouraud span).
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <map>
#include <set>
#include <random>
#include <vector>

#include "hls/types.hpp"

namespace {

constexpr int n = 4096;

struct operands {
  std::vector<std::int64_t> a, b;
  std::vector<hls::sint<18>> ha, hb;
  operands() {
    std::mt19937 rng(1);
    for (int i = 0; i < n; ++i) {
      const int x = static_cast<int>(rng() % (1 << 18)) - (1 << 17), y = static_cast<int>(rng() % (1 << 18)) - (1 << 17);
      a.push_back(x);
      b.push_back(y);
      ha.emplace_back(x);
      hb.emplace_back(y);
    }
  }
};
const operands& data() {
  static const operands d;
  return d;
}

void mac_native(benchmark::State& state) {
  const auto& d = data();
  for (auto _ : state) {
    std::int64_t acc = 0;
    for (int i = 0; i < n; ++i) acc += d.a[i] * d.b[i];
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(mac_native);

void mac_hls(benchmark::State& state) {
  const auto& d = data();
  for (auto _ : state) {
    hls::sint<48> acc;
    for (int i = 0; i < n; ++i) acc = hls::wrap<hls::sint<48>>(acc + d.ha[i] * d.hb[i]);
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(mac_hls);

// A span of 4096 pixels: the intensity steps by a constant delta, each pixel takes its
// integer part, clamped to 14 bits.
void lerp_native(benchmark::State& state) {
  std::vector<std::uint16_t> out(n);
  for (auto _ : state) {
    std::int64_t v = 3 << 16, dv = 245;  // 11.16 fixed point in a native word
    for (int i = 0; i < n; ++i) {
      const std::int64_t whole = v >> 16;
      out[i] = static_cast<std::uint16_t>(whole < 0 ? 0 : whole > 16383 ? 16383 : whole);
      v = (v + dv) & ((1LL << 27) - 1);
      v = v >= (1LL << 26) ? v - (1LL << 27) : v;  // wrap to 27 bits, as the hls loop does
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(lerp_native);

void lerp_hls(benchmark::State& state) {
  using value = hls::sfixed<27, 11>;
  std::vector<hls::uint<14>> out(n);
  for (auto _ : state) {
    value v = hls::from_double<value, hls::quant::truncate, hls::overflow::wrap>(3.0);
    const value dv = value::from_raw_int(hls::sint<27>(245));
    for (int i = 0; i < n; ++i) {
      out[i] = hls::resize<hls::uint<14>, hls::quant::truncate, hls::overflow::saturate>(v);
      v = hls::wrap<value>(v + dv);
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(lerp_hls);

// Prints hls/native time ratios after the usual table.
class ratio_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    // With repetitions, the median aggregate stands for the benchmark.
    for (const auto& r : runs) {
      const std::string name = r.run_name.function_name;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      if (r.run_type == Run::RT_Iteration && medians_.count(name)) continue;
      if (r.run_type == Run::RT_Aggregate) medians_.insert(name);
      times_[name] = r.GetAdjustedRealTime();
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const std::string loop : {"mac", "lerp"}) {
      const auto h = times_.find(loop + "_hls"), nat = times_.find(loop + "_native");
      if (h != times_.end() && nat != times_.end()) {
        fmt::print("ratio {}: hls / native int64_t = {:.2f} (goal: at most 1.30)\n", loop, h->second / nat->second);
      }
    }
  }

 private:
  std::map<std::string, double> times_;
  std::set<std::string> medians_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  ratio_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
