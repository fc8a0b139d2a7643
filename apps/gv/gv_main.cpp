// The geometric-visualisation configuration's main program (tailor-gv, and tailor-render
// --config gv): renders gv scenes through the colour pipeline in every view, checks them
// against each other and the reference, and writes frames, a report with each frame's
// pipeline statistics, the benchmark's figures and a plot of cycles per frame.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/gv/gv_job.hpp"
#include "apps/gv/gv_main.hpp"
#include "host/scene.hpp"
#include "raster/config.hpp"
#include "raster/depth_test.hpp"

namespace {

template <class C>
int colour_main(int argc, char** argv) {
  const std::string configuration = C::name;
  CLI::App app{"tailor-gv: the geometric-visualisation pipeline (" + configuration + ") on scenes, in every view"};
  std::vector<std::string> scenes;
  tailor::gv::job_options o;
  o.configuration = configuration;
  // A depth word's pixels each written cycle pair (a read and a write): 2 -> 1, 1 -> 0.5.
  o.bank_limit = tailor::raster::depth_format_of<C::spec.depth_bits>::pixels_per_word / 2.0;
  o.out_dir = "out/" + configuration;
  app.add_option("scenes", scenes, "gv scene files (docs/scene.md); none: the built-in plot");
  app.add_option("-o,--out", o.out_dir, "output folder (default: out/" + configuration + ")");
  app.add_option("--first", o.first_frame, "first frame (default: 0)");
  app.add_option("--frames", o.frame_count, "number of frames (default: all)");
  app.add_option("--netlist-every", o.netlist_every, "also interpret the netlist every n-th frame, from reset (default: 0, never)");
  bool no_cycle = false, no_rtl = false, no_png = false;
  app.add_flag("--no-cycle-model", no_cycle, "skip the cycle model");
  app.add_flag("--no-rtl", no_rtl, "skip the Verilated RTL");
  app.add_flag("--no-frames", no_png, "do not write PNG frames");
  app.add_option("--clock-mhz", o.clock_mhz, "clock for frame rates (default: 40, the paper's XCV1000)");
  app.add_option("--psnr-bar", o.psnr_bar, "fail when a frame is below this PSNR against the reference (default: 36 dB)");
  CLI11_PARSE(app, argc, argv);
  o.cycle_model = !no_cycle;
  o.rtl = !no_rtl;
  o.write_frames = !no_png;
  try {
    std::vector<tailor::host::scene> list;
    if (scenes.empty()) list.push_back(tailor::host::builtin_gv_plot());
    for (const auto& f : scenes) list.push_back(tailor::host::load_scene(f));
    for (const auto& s : list) {
      if (s.pipeline != tailor::host::pipeline_kind::gv) {
        std::cerr << "tailor-gv: " << s.file << " is an infrared scene; tailor-ir renders it (docs/ir-model.md)\n";
        return 1;
      }
    }
    nlohmann::json report = {{"tool", "tailor-gv"}, {"configuration", configuration},
                             {"clock_mhz", o.clock_mhz}, {"scenes", nlohmann::json::array()}};
    std::string summary;
    const std::string root = o.out_dir;
    bool ok = true;
    for (const auto& s : list) {
      auto so = o;
      so.out_dir = (std::filesystem::path(root) / s.name).string();
      std::filesystem::create_directories(so.out_dir);
      std::cerr << "tailor-gv: scene " << s.name << " (" << s.triangles() << " triangles, " << s.frames << " frames)\n";
      const auto r = tailor::gv::run_scene(s, so, [](const std::string& line) { std::cerr << "  " << line << "\n"; });
      const nlohmann::json j = r.to_json(so);
      ok = ok && j["all_views_matched"].get<bool>() && j["figures"]["worst_psnr_db"].get<double>() >= so.psnr_bar;
      report["scenes"].push_back(j);
      summary += r.summary(so);
      if (r.timed) {
        std::ofstream(std::filesystem::path(so.out_dir) / "cycles.svg") << r.cycles_plot_svg();
        summary += "  plot of cycles per frame: " + (std::filesystem::path(so.out_dir) / "cycles.svg").string() + "\n";
      }
      if (so.write_frames) summary += "  frames in " + so.out_dir + "/frames\n";
      summary += "\n";
    }
    std::ofstream(std::filesystem::path(root) / "report.json") << report.dump(2) << "\n";
    std::ofstream(std::filesystem::path(root) / "summary.txt") << summary;
    std::cout << summary << "report: " << (std::filesystem::path(root) / "report.json").string() << "\n";
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "tailor-gv: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace

int tailor::gv::gv_main(int argc, char** argv) { return colour_main<tailor::raster::gv_config>(argc, argv); }
int tailor::gv::gv32_main(int argc, char** argv) { return colour_main<tailor::raster::gv32_config>(argc, argv); }
