// The infrared pipeline's figures: exact cycle counts (frames of the fly-by, fill pixels per
// cycle on long spans, setup cycles per triangle), and timed runs side by side: the untimed
// C-sim against Mesa's llvmpipe on one thread rendering the same triangles, the cycle model
// and the Verilated RTL.
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <set>

#include "Vraster_ir_adapter.hpp"
#include "host/to_fixed.hpp"
#include "raster/top.hpp"
#include "raster/tops.hpp"
#include "tb/cosim.hpp"
#include "tb/raster_run.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor;
using C = raster::ir_config;
using V = hls::value_domain;

struct flyby {
  host::scene scene = host::builtin_ir_flyby();
  host::texture_placement textures = host::place_textures(scene);
  std::vector<host::frame_geometry> geometry;
  std::vector<raster::frame_job<C>> jobs;
  flyby() {
    for (int f = 0; f < scene.frames; ++f) {
      geometry.push_back(host::project_frame(scene, f));
      host::quantise_stats q;
      jobs.push_back(host::to_fixed(scene, geometry.back(), textures, q));
    }
  }
};
const flyby& data() {
  static const flyby d;
  return d;
}
const hls::net::design& design() {
  static const auto d = raster::trace_raster_top<C, false>();
  return d;
}

// ---- exact figures ----

void print_frame_cycles() {
  const auto ports = tb::port_names::of(design());
  const int reset = tb::reset_to_fill_pipelines(design());
  std::vector<long long> cycles;
  long long build = 0, fill = 0;
  for (const auto& job : data().jobs) {
    tb::rtl_view<Vraster_ir_adapter> rtl;
    const auto r = tb::run_frame(rtl, ports, tb::prepare(job, tb::partition::all_hardware), reset);
    cycles.push_back(static_cast<long long>(r.cycles));
    build += static_cast<long long>(r.status.at("build_cycles"));
    fill += static_cast<long long>(r.status.at("fill_cycles"));
  }
  double mean = 0;
  for (auto c : cycles) mean += static_cast<double>(c);
  mean /= static_cast<double>(cycles.size());
  const auto [lo, hi] = std::minmax_element(cycles.begin(), cycles.end());
  fmt::print("fly-by, every stage in hardware (parallel setup, {} frames):\n", cycles.size());
  fmt::print("  cycles per frame: mean {:.0f}, min {}, max {} (goal: mean at most 11500)\n", mean, *lo, *hi);
  fmt::print("  phases: build {:.0f}, fill {:.0f} cycles a frame on average\n", static_cast<double>(build) / cycles.size(),
             static_cast<double>(fill) / cycles.size());
  fmt::print("  frame rate at 40 MHz: {:.0f} fps mean, {:.0f} fps worst frame (Onyx2 estimate 2750, XCV1000 330)\n",
             40e6 / mean, 40e6 / static_cast<double>(*hi));
}

// Cycles for the fill unit alone to fill a stream of spans, from the first span taken to
// the last pixel written.
long long fill_cycles(const std::vector<raster::fill_item<C, V>>& items, const raster::frame_job<C>& job,
                      const std::vector<raster::triangle_record<C, V>>& records, long long& pixels) {
  raster::span_filler<C, V> f;
  for (int r = 0; r < 4; ++r) {
    f.tick();
    f.commit(true);
  }
  for (std::size_t i = 0; i < records.size(); ++i) {
    f.table_write = hls::uint<1>(1);
    f.table_id = raster::triangle_id<C, V>(i);
    f.table_data = raster::shading_of<C>(records[i]);
    f.tick();
    f.commit();
  }
  f.table_write = hls::uint<1>(0);
  std::size_t next = 0;
  long long cycle = 0, first = -1, last = 0;
  std::uint32_t texture_word = 0;
  const auto before = f.pixel_count.to_uint64();
  for (; cycle < 1000000; ++cycle) {
    f.constants = job.constants;
    f.texture_rdata = hls::uint<32>(texture_word);
    f.spans.valid = hls::uint<1>(next < items.size());
    if (next < items.size()) f.spans.data = items[next];
    f.tick();
    if (static_cast<bool>(f.texture.read)) {
      const auto w = static_cast<std::size_t>(f.texture.addr.to_uint64()) - job.texture_base;
      texture_word = w < job.texture_words.size() ? job.texture_words[w] : 0;
    }
    bool wrote = false;
    for (const auto& b : static_cast<const std::array<raster::bank_request<V>, 3>&>(f.frame)) wrote = wrote || static_cast<bool>(b.write);
    if (wrote) last = cycle;
    if (next < items.size() && static_cast<bool>(f.spans.ready)) {
      if (first < 0) first = cycle;
      ++next;
    }
    const bool idle = static_cast<bool>(f.idle);
    f.commit();
    if (next == items.size() && idle) break;
  }
  pixels = static_cast<long long>(f.pixel_count.to_uint64() - before);
  return last - first + 1;
}

void print_fill_rate() {
  std::vector<raster::fill_item<C, V>> untextured, textured;
  const auto& job = data().jobs[30];
  raster::csim<C> sim;
  std::vector<std::uint16_t> frame;
  sim.render(job, frame);
  for (int y = 0; y < C::height; ++y) {
    const auto& line = sim.line(y);
    for (int k = 0; k < line.count; ++k) {
      const auto& e = line.entry[static_cast<std::size_t>(k)];
      if (e.x1.to_uint64() - e.x0.to_uint64() + 1 < 16) continue;
      raster::fill_item<C, V> item;
      item.y = raster::line_y<C, V>(y);
      item.entry = e;
      const bool bg = e.tri.to_uint64() == static_cast<std::uint64_t>(raster::background_id<C>);
      const bool tex = !bg && static_cast<bool>(sim.records()[e.tri.to_uint64()].shading.textured);
      (tex ? textured : untextured).push_back(item);
    }
  }
  long long px = 0;
  const long long c = fill_cycles(untextured, job, sim.records(), px);
  fmt::print("fill on spans of 16 pixels or more (frame 30):\n");
  fmt::print("  untextured: {} spans, {} pixels in {} cycles: {:.2f} pixels a cycle (goal: at least 5.5 of {})\n",
             untextured.size(), px, c, static_cast<double>(px) / static_cast<double>(c), C::lanes);
  long long tpx = 0;
  const long long tc = fill_cycles(textured, job, sim.records(), tpx);
  if (!textured.empty()) {
    fmt::print("  textured:   {} spans, {} pixels in {} cycles: {:.2f} pixels a cycle (one texel read a cycle)\n",
               textured.size(), tpx, tc, static_cast<double>(tpx) / static_cast<double>(tc));
  }
}

template <class Unit>
long long setup_cycles(const std::vector<raster::input_triangle<C, V>>& in) {
  Unit u;
  for (int r = 0; r < 20; ++r) {
    u.tick();
    u.commit(true);
  }
  std::size_t next = 0, out = 0;
  long long cycle = 0;
  for (; out < in.size(); ++cycle) {
    u.in.valid = hls::uint<1>(next < in.size());
    if (next < in.size()) u.in.data = in[next];
    u.out.ready = hls::uint<1>(1);
    u.tick();
    if (static_cast<bool>(u.out.valid)) ++out;
    if (next < in.size() && static_cast<bool>(u.in.ready)) ++next;
    u.commit();
  }
  return cycle;
}

void print_setup_rate() {
  std::vector<raster::input_triangle<C, V>> all;
  for (const auto& j : data().jobs) all.insert(all.end(), j.triangles.begin(), j.triangles.end());
  const auto n = static_cast<double>(all.size());
  const long long p = setup_cycles<raster::setup_parallel<C, V>>(all);
  const long long s = setup_cycles<raster::setup_serial<C, V>>(all);
  fmt::print("setup, {} triangles back to back:\n", all.size());
  fmt::print("  parallel: {:.2f} cycles a triangle ({} cycles, latency {}) (goal: at most 16; paper: 54)\n",
             static_cast<double>(p - raster::setup_parallel_stages) / n, p, raster::setup_parallel_stages);
  fmt::print("  serial:   {:.2f} cycles a triangle, one multiplier (paper: 187)\n", static_cast<double>(s) / n);
  fmt::print("  (the command fetch feeds one triangle every {} cycles: {} words over 4 banks)\n",
             raster::command_lists<C>::triangle_groups, raster::command_lists<C>::triangle_words);
}

// ---- timed ----

void csim_frame(benchmark::State& state) {
  raster::csim<C> sim;
  std::vector<std::uint16_t> frame;
  std::size_t f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.render(data().jobs[f], frame));
    f = (f + 1) % data().jobs.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(csim_frame)->Unit(benchmark::kMicrosecond);

// Mesa llvmpipe (OSMesa, one thread) drawing the same screen-space triangles with Gouraud
// shading and a depth test into a 128x128 buffer.
void llvmpipe_frame(benchmark::State& state) {
  setenv("LP_NUM_THREADS", "1", 1);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  std::vector<unsigned char> buffer(C::width * C::height * 4);
  if (!ctx || !OSMesaMakeCurrent(ctx, buffer.data(), GL_UNSIGNED_BYTE, C::width, C::height)) {
    state.SkipWithError("OSMesa is not available");
    return;
  }
  glViewport(0, 0, C::width, C::height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0, C::width, C::height, 0, -1, 1);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glEnable(GL_DEPTH_TEST);
  glShadeModel(GL_SMOOTH);
  std::size_t f = 0;
  for (auto _ : state) {
    const auto& g = data().geometry[f];
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    for (const auto& t : g.triangles) {
      for (const auto& v : t.v) {
        const float grey = static_cast<float>(v.intensity / 16383.0);
        glColor3f(grey, grey, grey);
        glVertex3d(v.x, v.y, -(1 - 2 * v.q));
      }
    }
    glEnd();
    glFinish();
    f = (f + 1) % data().geometry.size();
  }
  OSMesaDestroyContext(ctx);
  state.SetItemsProcessed(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(llvmpipe_frame)->Unit(benchmark::kMicrosecond);

void cycle_model_frame(benchmark::State& state) {
  const auto ports = tb::port_names::of(design());
  const auto image = tb::prepare(data().jobs[30], tb::partition::all_hardware);
  std::uint64_t cycles = 0, passes = 0;
  for (auto _ : state) {
    tb::value_view view(raster::make_raster_top_model<C, false>());
    cycles += tb::run_frame(view, ports, image, tb::reset_to_fill_pipelines(design())).cycles;
    passes += view.block().passes();
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
  // Runs of the top's behaviour() a cycle: 1 when every cycle settles in one pass.
  state.counters["top_passes"] = static_cast<double>(passes) / static_cast<double>(cycles);
}
BENCHMARK(cycle_model_frame)->Unit(benchmark::kMillisecond);

void verilator_frame(benchmark::State& state) {
  const auto ports = tb::port_names::of(design());
  const auto image = tb::prepare(data().jobs[30], tb::partition::all_hardware);
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    tb::rtl_view<Vraster_ir_adapter> view;
    cycles += tb::run_frame(view, ports, image, tb::reset_to_fill_pipelines(design())).cycles;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(verilator_frame)->Unit(benchmark::kMillisecond);

void netlist_frame(benchmark::State& state) {
  const auto ports = tb::port_names::of(design());
  const auto image = tb::prepare(data().jobs[30], tb::partition::all_hardware);
  std::uint64_t cycles = 0;
  for (auto _ : state) {
    tb::netlist_view view(design());
    cycles += tb::run_frame(view, ports, image, tb::reset_to_fill_pipelines(design())).cycles;
  }
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(netlist_frame)->Unit(benchmark::kMillisecond)->Iterations(2);

// Prints C-sim / llvmpipe side by side after the table.
class ratio_reporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      const std::string name = r.run_name.function_name;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      if (r.run_type == Run::RT_Iteration && medians_.count(name)) continue;
      if (r.run_type == Run::RT_Aggregate) medians_.insert(name);
      seconds_[name] = r.GetAdjustedRealTime() / 1e6;  // microseconds per frame in this table
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (seconds_.count("csim_frame") && seconds_.count("llvmpipe_frame")) {
      const double c = seconds_["csim_frame"], l = seconds_["llvmpipe_frame"];
      fmt::print("untimed C-sim {:.0f} fps, llvmpipe (one thread, same triangles, no texture) {:.0f} fps: "
                 "the bit-accurate C-sim is {:.2f}x llvmpipe's rate\n", 1 / c, 1 / l, l / c);
    }
  }

 private:
  std::map<std::string, double> seconds_;
  std::set<std::string> medians_;
};

}  // namespace

int main(int argc, char** argv) {
  print_frame_cycles();
  print_fill_rate();
  print_setup_rate();
  std::fflush(stdout);
  benchmark::Initialize(&argc, argv);
  ratio_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
}
