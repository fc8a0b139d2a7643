// The infrared configuration's main program (tailor-ir, and tailor-render --config ir):
// renders infrared scenes through the bit-accurate pipeline in every view, checks them
// against each other and the reference, and writes frames and a report.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "apps/ir/frame_record.hpp"
#include "apps/ir/ir_job.hpp"
#include "apps/ir/ir_main.hpp"
#include "host/scene.hpp"
#include "raster/config.hpp"

int tailor::ir::ir_main(int argc, char** argv) {
  CLI::App app{"tailor-ir: the infrared pipeline on scenes, in every view"};
  std::vector<std::string> scenes;
  tailor::ir::job_options o;
  bool builtin = false;
  app.add_option("scenes", scenes, "scene files (docs/scene.md); none: the built-in fly-by");
  app.add_flag("--builtin", builtin, "also render the built-in fly-by");
  app.add_option("-o,--out", o.out_dir, "output folder (default: out/ir)");
  app.add_option("--first", o.first_frame, "first frame (default: 0)");
  app.add_option("--frames", o.frame_count, "number of frames (default: all)");
  app.add_option("--netlist-every", o.netlist_every, "also interpret the netlist every n-th frame (default: 0, never)");
  bool no_cycle = false, no_rtl = false, no_host = false, no_png = false;
  app.add_flag("--no-cycle-model", no_cycle, "skip the cycle model");
  app.add_flag("--no-rtl", no_rtl, "skip the Verilated RTL");
  app.add_flag("--no-host-partition", no_host, "skip the partition with setup and insertion on the host");
  app.add_flag("--no-frames", no_png, "do not write PNG frames");
  app.add_flag("--serial-setup", o.serial_setup, "the top with the serial (one-multiplier) setup unit");
  app.add_option("--clock-mhz", o.clock_mhz, "clock for frame rates (default: 40, the paper's)");
  std::string record_file, expect_file;
  app.add_option("--record", record_file, "write each frame's hash and cycle counts to this file");
  app.add_option("--expect", expect_file, "compare each frame's hash and cycle counts with this record (exit 1 on a difference)");
  CLI11_PARSE(app, argc, argv);
  o.cycle_model = !no_cycle;
  o.rtl = !no_rtl;
  o.host_partition = !no_host;
  o.write_frames = !no_png;
  try {
    std::vector<tailor::host::scene> list;
    if (scenes.empty() || builtin) list.push_back(tailor::host::builtin_ir_flyby());
    for (const auto& f : scenes) list.push_back(tailor::host::load_scene(f));
    for (const auto& s : list) {
      if (s.pipeline != tailor::host::pipeline_kind::ir) {
        std::cerr << "tailor-ir: " << s.file << " is a gv scene; tailor-gv-reference renders it (docs/gv-model.md)\n";
        return 1;
      }
    }
    nlohmann::json report = {{"tool", "tailor-ir"}, {"configuration", tailor::raster::ir_config::name},
                             {"clock_mhz", o.clock_mhz}, {"setup", o.serial_setup ? "serial" : "parallel"},
                             {"scenes", nlohmann::json::array()}};
    std::string summary;
    const std::string root = o.out_dir;
    for (const auto& s : list) {
      auto so = o;
      so.out_dir = (std::filesystem::path(root) / s.name).string();
      std::cerr << "tailor-ir: scene " << s.name << " (" << s.triangles() << " triangles, " << s.frames << " frames)\n";
      const auto r = tailor::ir::run_scene(s, so, [](const std::string& line) { std::cerr << "  " << line << "\n"; });
      report["scenes"].push_back(r.to_json(so));
      summary += r.summary(so) + "  frames in " + so.out_dir + "/frames (value = PNG >> 2)\n\n";
    }
    std::filesystem::create_directories(root);
    std::ofstream(std::filesystem::path(root) / "report.json") << report.dump(2) << "\n";
    std::ofstream(std::filesystem::path(root) / "summary.txt") << summary;
    std::cout << summary << "report: " << (std::filesystem::path(root) / "report.json").string() << "\n";
    bool all = true;
    for (const auto& sc : report["scenes"]) all = all && sc["all_views_matched"].get<bool>();
    if (!record_file.empty()) {
      std::ofstream out(record_file);
      if (!out) throw std::runtime_error("cannot write the record " + record_file);
      out << tailor::ir::record_text(tailor::ir::record_of(report));
      std::cout << "record: " << record_file << "\n";
    }
    if (!expect_file.empty()) {
      std::ifstream in(expect_file);
      if (!in) throw std::runtime_error("cannot read the record " + expect_file);
      nlohmann::json recorded;
      try {
        recorded = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(expect_file + ": " + e.what());
      }
      std::vector<std::string> differences;
      try {
        differences = tailor::ir::compare_with_record(recorded, report);
      } catch (const std::exception& e) {
        throw std::runtime_error(expect_file + ": " + e.what());
      }
      for (const auto& d : differences) std::cout << "differs from " << expect_file << ": " << d << "\n";
      if (differences.empty()) std::cout << "every frame's hash and cycle counts as in " << expect_file << "\n";
      all = all && differences.empty();
    }
    return all ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "tailor-ir: " << e.what() << "\n";
    return 2;
  }
}
