// The gv plot's frames a second, side by side in one run: the untimed C-sim (host lighting and
// projection, quantisation, colour_csim<gv_config>) against Mesa's llvmpipe on one thread
// (OSMesa) drawing the same window triangles after the same host lighting and projection
// (docs/gv-model.md, "Against llvmpipe"). Prints medians over repetitions and writes JSON.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "host/gv_to_fixed.hpp"
#include "reference/osmesa_renderer.hpp"

namespace {

namespace h = tailor::host;
namespace r = tailor::raster;
namespace ref = tailor::reference;
using C = r::gv_config;

double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Every thread of the process: llvmpipe's rasteriser thread works beside the caller's.
double process_cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::string lp_num_threads() {
  const char* v = std::getenv("LP_NUM_THREADS");
  return v ? v : "(unset)";
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

// Seconds of one frame's parts in one repetition.
struct timing {
  double host = 0;        // light_gv_frame + project_lit: both sides need it
  double quantise = 0;    // to_fixed_gv
  double csim = 0;        // to_fixed_gv + colour_csim::render
  double gl = 0;          // vertex arrays + draw + glFinish, w = 1/q
  double gl_cpu = 0;      // the process's CPU time over that
  double gl_projective = 0;  // the same with projective texture coordinates
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gv_llvmpipe_bench: the gv C-sim's frames a second against llvmpipe on one thread"};
  std::string scene_file, json_path;
  std::vector<int> frames;
  int repetitions = 5;
  app.add_option("scene", scene_file, "a gv scene file (default: the built-in gv_plot)");
  app.add_option("-f,--frame", frames, "frames to time (default: all)");
  app.add_option("-r,--repetitions", repetitions, "timed passes over the frames (default: 5); medians are printed")
      ->check(CLI::Range(1, 1000));
  app.add_option("--json", json_path, "also write the figures to this JSON file");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto s = scene_file.empty() ? h::builtin_gv_plot() : h::load_scene(scene_file);
    if (s.pipeline != h::pipeline_kind::gv) throw std::invalid_argument(s.file + " is not a gv scene");
    if (frames.empty())
      for (int f = 0; f < s.frames; ++f) frames.push_back(f);
    for (const int f : frames)
      if (f < 0 || f >= s.frames) throw std::invalid_argument(fmt::format("{} has frames 0..{}, not {}", s.name, s.frames - 1, f));
    constexpr int W = C::width, H = C::height;
    constexpr double guard = 256;  // the gv C-sim's guard band (docs/gv-model.md)

    // Once a run, as a GL application uploads its textures once: the texture bank's words and
    // the GL texture objects.
    const auto textures = h::place_gv_textures(s);
    r::colour_csim<C> sim;
    ref::osmesa_renderer gl(s, W, H, ref::gl_perspective::by_w);
    ref::osmesa_renderer gl_projective(s, W, H, ref::gl_perspective::projective_texcoords);
    fmt::print("{}: {} triangles, {} frames timed, {} repetitions, {}x{}\n", s.name, s.triangles(), frames.size(), repetitions, W, H);
    fmt::print("llvmpipe: {}, {}; LP_NUM_THREADS={}\n", gl.renderer(), gl.version(), lp_num_threads());

    // An untimed pass first: llvmpipe compiles its shader variants on first use, and every
    // buffer grows to its size. It also checks that the two sides draw the same picture.
    std::vector<double> agreement;
    std::vector<std::size_t> window_triangles;
    std::vector<long long> written;
    for (const int f : frames) {
      const auto window = h::project_lit(s, h::light_gv_frame(s, f, W, H), W, H, guard);
      h::gv_quantise_stats q;
      std::vector<std::uint32_t> words;
      written.push_back(sim.render(h::to_fixed_gv(s, window, textures, q), words).passed);
      gl.draw(window);
      gl_projective.draw(window);
      agreement.push_back(h::psnr(gl.image(), h::image_of_frame<C>(words)));
      window_triangles.push_back(window.triangles.size());
    }

    std::vector<std::vector<timing>> runs(static_cast<std::size_t>(repetitions), std::vector<timing>(frames.size()));
    std::vector<std::uint32_t> words;
    for (auto& run : runs) {
      for (std::size_t i = 0; i < frames.size(); ++i) {
        auto& t = run[i];
        double t0 = wall_now();
        const auto window = h::project_lit(s, h::light_gv_frame(s, frames[i], W, H), W, H, guard);
        double t1 = wall_now();
        h::gv_quantise_stats q;
        const auto job = h::to_fixed_gv(s, window, textures, q);
        const double tq = wall_now();
        sim.render(job, words);
        double t2 = wall_now();
        const double c0 = process_cpu_now();
        gl.draw(window);
        const double c1 = process_cpu_now();
        double t3 = wall_now();
        gl_projective.draw(window);
        double t4 = wall_now();
        t = {t1 - t0, tq - t1, t2 - t1, t3 - t2, c1 - c0, t4 - t3};
      }
    }

    // Figures of the whole sample in each repetition, then their medians.
    const auto n = static_cast<double>(frames.size());
    auto over_runs = [&](auto per_frame) {
      std::vector<double> v;
      for (const auto& run : runs) {
        double total = 0;
        for (const auto& t : run) total += per_frame(t);
        v.push_back(total);
      }
      return v;
    };
    auto fps = [&](auto per_frame) {
      auto v = over_runs(per_frame);
      for (auto& x : v) x = n / x;
      return median(v);
    };
    const double csim_fps = fps([](const timing& t) { return t.host + t.csim; });
    const double gl_fps = fps([](const timing& t) { return t.host + t.gl; });
    const double gl_projective_fps = fps([](const timing& t) { return t.host + t.gl_projective; });
    const double csim_alone_fps = fps([](const timing& t) { return t.csim; });
    const double gl_alone_fps = fps([](const timing& t) { return t.gl; });
    const double host_ms = 1e3 * median(over_runs([](const timing& t) { return t.host; })) / n;
    const double quantise_ms = 1e3 * median(over_runs([](const timing& t) { return t.quantise; })) / n;
    const double cpu_over_wall =
        median(over_runs([](const timing& t) { return t.gl_cpu; })) / median(over_runs([](const timing& t) { return t.gl; }));

    fmt::print("\nper frame, medians of {} repetitions (ms; C-sim includes quantise; projective: llvmpipe with projective\n"
               "texture coordinates); PSNR of llvmpipe's frame against the C-sim's (dB):\n",
               repetitions);
    fmt::print("{:>5} {:>9} {:>9} {:>7} {:>9} {:>9} {:>9} {:>10} {:>8}\n", "frame", "triangles", "written", "host", "quantise",
               "C-sim", "llvmpipe", "projective", "PSNR");
    nlohmann::json per_frame = nlohmann::json::array();
    for (std::size_t i = 0; i < frames.size(); ++i) {
      auto med = [&](double timing::*part) {
        std::vector<double> v;
        for (const auto& run : runs) v.push_back(1e3 * (run[i].*part));
        return median(v);
      };
      const double host = med(&timing::host), quantise = med(&timing::quantise), csim = med(&timing::csim),
                   g = med(&timing::gl), gp = med(&timing::gl_projective);
      fmt::print("{:>5} {:>9} {:>9} {:>7.2f} {:>9.2f} {:>9.2f} {:>9.2f} {:>10.2f} {:>8.2f}\n", frames[i], window_triangles[i],
                 written[i], host, quantise, csim, g, gp, agreement[i]);
      per_frame.push_back({{"frame", frames[i]}, {"window_triangles", window_triangles[i]}, {"csim_pixels_written", written[i]},
                           {"host_ms", host}, {"quantise_ms", quantise}, {"csim_ms", csim}, {"llvmpipe_ms", g}, {"llvmpipe_projective_ms", gp},
                           {"psnr_llvmpipe_against_csim_db", agreement[i]}});
    }
    const double ratio = csim_fps / gl_fps;
    fmt::print("\nwhole frames, host lighting and projection ({:.2f} ms a frame) included on both sides; medians of {}:\n",
               host_ms, repetitions);
    fmt::print("  untimed C-sim (quantise, colour_csim<gv_config>):       {:7.1f} fps (quantise {:.2f} ms a frame)\n", csim_fps,
               quantise_ms);
    fmt::print("  llvmpipe, one thread (vertex arrays, draw, glFinish):  {:7.1f} fps\n", gl_fps);
    fmt::print("  llvmpipe, one thread, projective texture coordinates:  {:7.1f} fps\n", gl_projective_fps);
    fmt::print("  C-sim / llvmpipe: {:.2f}x (goal: at least 1.0x)\n", ratio);
    fmt::print("without the host's part: C-sim {:.1f} fps, llvmpipe {:.1f} fps: {:.2f}x\n", csim_alone_fps, gl_alone_fps,
               csim_alone_fps / gl_alone_fps);
    fmt::print("llvmpipe's process CPU time over its wall time: {:.2f} (above 1: more than one core at work)\n", cpu_over_wall);

    if (!json_path.empty()) {
      const nlohmann::json j = {
          {"scene", s.name},
          {"width", W},
          {"height", H},
          {"triangles", s.triangles()},
          {"frames", frames},
          {"repetitions", repetitions},
          {"renderer", gl.renderer()},
          {"gl_version", gl.version()},
          {"lp_num_threads", lp_num_threads()},
          {"host_ms_per_frame", host_ms},
          {"quantise_ms_per_frame", quantise_ms},
          {"csim_fps", csim_fps},
          {"llvmpipe_fps", gl_fps},
          {"llvmpipe_projective_fps", gl_projective_fps},
          {"csim_over_llvmpipe", ratio},
          {"csim_fps_without_host", csim_alone_fps},
          {"llvmpipe_fps_without_host", gl_alone_fps},
          {"llvmpipe_cpu_over_wall", cpu_over_wall},
          {"per_frame", per_frame},
      };
      if (const auto dir = std::filesystem::path(json_path).parent_path(); !dir.empty()) std::filesystem::create_directories(dir);
      std::ofstream out(json_path);
      out << j.dump(2) << "\n";
      if (!out) throw std::runtime_error("cannot write " + json_path);
      fmt::print("figures in {}\n", json_path);
    }
  } catch (const h::scene_error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gv_llvmpipe_bench: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
