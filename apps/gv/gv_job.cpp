// The geometric-visualisation job: frames through every view, compared, measured, reported.
#include "apps/gv/gv_job.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <numeric>
#include <optional>

#include "Vcolour_raster_gv32_adapter.hpp"
#include "Vcolour_raster_gv_adapter.hpp"
#include "host/gv_to_fixed.hpp"
#include "raster/tops.hpp"
#include "reference/gv_reference.hpp"
#include "tb/colour_run.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::gv {

namespace {

using V = hls::value_domain;

std::uint64_t at(const std::map<std::string, std::uint64_t>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? 0 : it->second;
}

// The cycles in which the fill's span emitter had nothing to emit while the frame ran.
std::uint64_t fill_starved(const frame_report& f) {
  const auto busy = at(f.status, "pixels_emit_busy") + at(f.status, "pixels_resolve_cycles") + at(f.status, "pixels_clear_cycles");
  return f.cycles > busy ? f.cycles - busy : 0;
}

// Fill-limited when the front end (fetch, setup, walk) waited on the fill for longer than
// the fill waited on it.
std::string limiting_stage(const frame_report& f) { return at(f.status, "walk_stalled") >= fill_starved(f) ? "fill" : "setup"; }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
}

template <class C, class Adapter>
scene_report run_scene_in(const host::scene& s, const job_options& o, const std::function<void(const std::string&)>& progress) {
  scene_report report;
  report.name = s.name;
  report.timed = o.cycle_model || o.rtl;
  const auto textures = host::place_gv_textures<C>(s);
  const auto design = raster::trace_colour_top<C>();
  const auto ports = tb::port_names::of(design);
  const int reset = tb::reset_to_fill_pipelines(design);
  tb::value_view model_view(raster::make_colour_top_model<C>());
  tb::rtl_view<Adapter> rtl_view;
  std::optional<tb::colour_session_for<C>> model, rtl;
  if (o.cycle_model) model.emplace(model_view, ports, reset);
  if (o.rtl) rtl.emplace(rtl_view, ports, reset);
  raster::colour_csim<C> csim;
  const auto frames_dir = std::filesystem::path(o.out_dir) / "frames";
  if (o.write_frames) std::filesystem::create_directories(frames_dir);
  const int last = o.frame_count < 0 ? s.frames : std::min(s.frames, o.first_frame + o.frame_count);
  for (int f = std::max(0, o.first_frame); f < last; ++f) {
    frame_report r;
    r.frame = f;
    const auto window = host::project_lit(s, host::light_gv_frame(s, f, C::width, C::height), C::width, C::height, 256);
    host::gv_quantise_stats q;
    const auto job = host::to_fixed_gv<C>(s, window, textures, q);
    r.sent = static_cast<long long>(job.triangles.size());
    r.degenerate = q.degenerate;
    r.no_pixel = q.no_pixel;
    std::vector<std::uint32_t> expected;
    const auto t0 = std::chrono::steady_clock::now();
    const auto n = csim.render(job, expected);
    r.csim_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.fragments = n.fragments;
    r.written = n.passed;
    r.textured = n.textured;
    const auto image = host::image_of_frame<C>(expected);
    const auto reference = reference::render_gv(s, f, C::width, C::height).image;
    r.psnr = host::psnr(image, reference);

    auto check = [&](const char* view, const tb::colour_frame_result& got) {
      if (!got.finished) {
        r.views_match = false;
        r.mismatches.push_back(std::string(view) + " did not finish");
        return;
      }
      if (got.frame != expected) {
        r.views_match = false;
        r.mismatches.push_back(std::string(view) + " frame differs from the C-sim");
      }
      if (r.status.empty()) {
        r.cycles = got.cycles;
        r.status = got.status;
      } else if (got.cycles != r.cycles || got.status != r.status) {
        r.views_match = false;
        r.mismatches.push_back(std::string(view) + " cycles or counters differ");
      }
      if (at(got.status, "pixels_written") != static_cast<std::uint64_t>(n.passed)) {
        r.views_match = false;
        r.mismatches.push_back(std::string(view) + " wrote another number of pixels than the C-sim");
      }
    };
    if (model) check("cycle model", model->render(job));
    if (rtl) check("Verilated RTL", rtl->render(job));
    if (o.netlist_every > 0 && (f - o.first_frame) % o.netlist_every == 0) {
      // From reset: the netlist is slow and runs only the sampled frames.
      tb::netlist_view netlist(design);
      tb::colour_session_for<C> once(netlist, ports, reset);
      const auto got = once.render(job);
      if (!got.finished || got.frame != expected) {
        r.views_match = false;
        r.mismatches.push_back("netlist frame differs from the C-sim");
      }
    }
    if (report.timed) r.limited_by = limiting_stage(r);
    if (o.write_frames) {
      host::write_png_rgb((frames_dir / fmt::format("frame_{:03}.png", f)).string(), image);
      host::write_png_rgb((frames_dir / fmt::format("reference_{:03}.png", f)).string(), reference);
    }
    progress(fmt::format("frame {:2}: {} triangles, {} pixels written, PSNR {:.2f} dB{}{}", f, r.sent, r.written, r.psnr,
                         report.timed ? fmt::format(", {} cycles ({}-limited)", r.cycles, r.limited_by) : "",
                         r.views_match ? "" : ", VIEWS DIFFER"));
    report.frames.push_back(std::move(r));
  }
  return report;
}

}  // namespace

scene_report run_scene(const host::scene& s, const job_options& o, const std::function<void(const std::string&)>& progress) {
  if (o.configuration == raster::gv_config::name) return run_scene_in<raster::gv_config, Vcolour_raster_gv_adapter>(s, o, progress);
  if (o.configuration == raster::gv32_config::name) {
    return run_scene_in<raster::gv32_config, Vcolour_raster_gv32_adapter>(s, o, progress);
  }
  throw std::invalid_argument("run_scene: '" + o.configuration + "' is not a colour configuration (gv, gv32)");
}

nlohmann::json scene_report::figures(const job_options& o) const {
  nlohmann::json j;
  std::vector<double> csim;
  double worst_psnr = 1e300;
  for (const auto& f : frames) {
    csim.push_back(f.csim_seconds);
    worst_psnr = std::min(worst_psnr, f.psnr);
  }
  j["frames"] = frames.size();
  j["worst_psnr_db"] = frames.empty() ? 0 : worst_psnr;
  j["csim_frames_per_second"] = median(csim) > 0 ? 1 / median(csim) : 0;
  if (!timed || frames.empty()) return j;
  std::uint64_t total = 0, worst = 0, long_cycles = 0, long_pixels = 0, hits = 0, misses = 0;
  std::uint64_t setup_triangles = 0, setup_cycles = 0, triangles = 0, setup_busy = 0;
  int fill_limited = 0, setup_limited = 0;
  for (const auto& f : frames) {
    total += f.cycles;
    worst = std::max(worst, f.cycles);
    long_cycles += at(f.status, "pixels_long_span_cycles");
    long_pixels += at(f.status, "pixels_long_span_fragments");
    hits += at(f.status, "texels_hits");
    misses += at(f.status, "texels_misses");
    triangles += at(f.status, "triangles");
    setup_busy += at(f.status, "setup_busy") + at(f.status, "setup_stalled");
    if (f.limited_by == "fill") {
      ++fill_limited;
    } else {
      ++setup_limited;
      setup_triangles += at(f.status, "triangles");
      setup_cycles += f.cycles;
    }
  }
  const double mean = static_cast<double>(total) / static_cast<double>(frames.size());
  j["mean_cycles_per_frame"] = mean;
  j["max_cycles_per_frame"] = worst;
  j["frames_per_second_at_clock"] = o.clock_mhz * 1e6 / mean;
  j["fill_limited_frames"] = fill_limited;
  j["setup_limited_frames"] = setup_limited;
  // The depth bank's read and write set the bank limit (docs/banks.md).
  j["textured_pixels_per_cycle_on_long_spans"] = long_cycles ? static_cast<double>(long_pixels) / static_cast<double>(long_cycles) : 0;
  j["bank_limit_pixels_per_cycle"] = o.bank_limit;
  j["front_end_cycles_per_triangle_setup_limited"] = setup_triangles ? static_cast<double>(setup_cycles) / static_cast<double>(setup_triangles) : 0;
  j["setup_cycles_per_triangle"] = triangles ? static_cast<double>(setup_busy) / static_cast<double>(triangles) : 0;
  j["texel_cache_hit_rate"] = hits + misses ? static_cast<double>(hits) / static_cast<double>(hits + misses) : 0;
  return j;
}

nlohmann::json scene_report::to_json(const job_options& o) const {
  nlohmann::json j = {{"scene", name}, {"figures", figures(o)}, {"frames", nlohmann::json::array()}};
  bool all = true;
  for (const auto& f : frames) {
    all = all && f.views_match;
    nlohmann::json fj = {{"frame", f.frame},         {"triangles_sent", f.sent},  {"degenerate", f.degenerate},
                         {"no_pixel_centre", f.no_pixel}, {"fragments", f.fragments}, {"written", f.written},
                         {"textured", f.textured},   {"psnr_db", f.psnr},          {"csim_seconds", f.csim_seconds},
                         {"views_match", f.views_match}, {"mismatches", f.mismatches}};
    if (timed) {
      fj["cycles"] = f.cycles;
      fj["limited_by"] = f.limited_by;
      fj["fill_starved_cycles"] = fill_starved(f);
      fj["status"] = f.status;
    }
    j["frames"].push_back(fj);
  }
  j["all_views_matched"] = all;
  return j;
}

std::string scene_report::summary(const job_options& o) const {
  const auto j = figures(o);
  std::string s = fmt::format("scene {}: {} frames, worst PSNR {:.2f} dB against the reference (bar {:.1f} dB)\n", name, frames.size(),
                              j["worst_psnr_db"].get<double>(), o.psnr_bar);
  bool all = true;
  for (const auto& f : frames) all = all && f.views_match;
  s += all ? "  every view drew every frame bit for bit as the C-sim\n" : "  VIEWS DIFFER (see report.json)\n";
  s += fmt::format("  C-sim: {:.1f} frames a second (median frame)\n", j["csim_frames_per_second"].get<double>());
  if (!timed || frames.empty()) return s;
  s += fmt::format("  cycles per frame: mean {:.0f}, max {} (goal: mean at most 228,000); {:.1f} fps at {:.0f} MHz\n",
                   j["mean_cycles_per_frame"].get<double>(), j["max_cycles_per_frame"].get<std::uint64_t>(),
                   j["frames_per_second_at_clock"].get<double>(), o.clock_mhz);
  s += fmt::format("  frames fill-limited {}, setup-limited {}\n", j["fill_limited_frames"].get<int>(), j["setup_limited_frames"].get<int>());
  s += fmt::format("  textured pixels a cycle on spans of 16 or more: {:.3f} (bank limit {:g}; goal 0.95 of it)\n",
                   j["textured_pixels_per_cycle_on_long_spans"].get<double>(), o.bank_limit);
  s += fmt::format("  setup: {:.2f} cycles a triangle in the setup unit; the front end {:.2f} a triangle on setup-limited frames\n",
                   j["setup_cycles_per_triangle"].get<double>(), j["front_end_cycles_per_triangle_setup_limited"].get<double>());
  s += fmt::format("  texel cache hit rate: {:.2f} %\n", 100 * j["texel_cache_hit_rate"].get<double>());
  return s;
}

std::string scene_report::cycles_plot_svg() const {
  // A stacked bar a frame: the fill emitting, the fill waiting on the front end (fetch,
  // setup, walk), the colour clear and resolve; a line at the goal.
  const int width = 900, height = 440, left = 70, bottom = 40, top_margin = 50;
  std::uint64_t peak = 228000;
  for (const auto& f : frames) peak = std::max(peak, f.cycles);
  const double scale = static_cast<double>(height - bottom - top_margin) / static_cast<double>(peak);
  const double bar = frames.empty() ? 1 : static_cast<double>(width - left - 20) / static_cast<double>(frames.size());
  std::string svg = fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{}" height="{}" font-family="sans-serif" font-size="12">)"
                                "\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
                                width, height);
  svg += fmt::format("<text x=\"{}\" y=\"18\">{}: cycles per frame (blue: fill emitting; orange: fill waiting on fetch and setup; grey: clear and resolve)</text>\n",
                     left, name);
  svg += fmt::format("<text x=\"{}\" y=\"{}\">strip under a bar: the frame is fill-limited (dark blue) or setup-limited (dark orange)</text>\n",
                     left, 36);
  auto y_of = [&](double v) { return static_cast<double>(height - bottom) - v * scale; };
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto& f = frames[i];
    const double x = left + static_cast<double>(i) * bar;
    const double emit = static_cast<double>(at(f.status, "pixels_emit_busy"));
    const double clear = static_cast<double>(at(f.status, "pixels_resolve_cycles") + at(f.status, "pixels_clear_cycles"));
    const double wait = static_cast<double>(fill_starved(f));
    double base = 0;
    for (const auto& [value, colour] : {std::pair{emit, "#3b6fb6"}, std::pair{wait, "#e08a2c"}, std::pair{clear, "#9a9a9a"}}) {
      svg += fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"{:.1f}\" height=\"{:.1f}\" fill=\"{}\"/>\n", x, y_of(base + value),
                         std::max(1.0, bar - 1), value * scale, colour);
      base += value;
    }
    // The frame's limiting stage, a strip under its bar.
    svg += fmt::format("<rect x=\"{:.1f}\" y=\"{}\" width=\"{:.1f}\" height=\"4\" fill=\"{}\"/>\n", x, height - bottom + 2,
                       std::max(1.0, bar - 1), f.limited_by == "fill" ? "#1d3d6e" : "#a35a10");
    if (i % 10 == 0) svg += fmt::format("<text x=\"{:.1f}\" y=\"{}\">{}</text>\n", x, height - bottom + 18, f.frame);
  }
  svg += fmt::format("<line x1=\"{}\" x2=\"{}\" y1=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"red\" stroke-dasharray=\"4\"/>\n", left, width - 20,
                     y_of(228000), y_of(228000));
  svg += fmt::format("<text x=\"{}\" y=\"{:.1f}\" fill=\"red\">goal 228,000</text>\n", width - 110, y_of(228000) - 4);
  for (int k = 0; k <= 4; ++k) {
    const double v = static_cast<double>(peak) * k / 4;
    svg += fmt::format("<text x=\"4\" y=\"{:.1f}\">{:.0f}k</text>\n", y_of(v) + 4, v / 1000);
  }
  svg += fmt::format("<text x=\"{}\" y=\"{}\">frame</text>\n</svg>\n", width / 2, height - 8);
  return svg;
}

}  // namespace tailor::gv
