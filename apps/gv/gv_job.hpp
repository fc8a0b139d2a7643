// The geometric-visualisation job: render a scene's frames through the colour pipeline in
// the chosen views (C-sim, cycle model, Verilated RTL, netlist on a sample), check that they
// agree bit for bit, measure them against the floating-point reference, and report the
// pipeline statistics of every frame with the benchmark's figures.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "host/scene.hpp"

namespace tailor::gv {

struct job_options {
  std::string configuration = "gv";  // a colour configuration: gv, or gv32 (raster/config.hpp)
  // Written pixels a cycle the depth bank allows (docs/banks.md): 1 with 16-bit depth (a word of
  // two read and written in two cycles), 0.5 with 24-bit (one a word).
  double bank_limit = 1;
  std::string out_dir = "out/gv";
  int first_frame = 0;
  int frame_count = -1;     // -1: every frame of the scene
  bool cycle_model = true;  // run the cycle model
  bool rtl = true;          // run the Verilated RTL
  int netlist_every = 0;    // also interpret the netlist every n-th frame, each from reset (0: never)
  bool write_frames = true; // PNGs of the pipeline's and the reference's frames
  double clock_mhz = 40;    // the paper's XCV1000 clock, for frame rates
  double psnr_bar = 36;     // every frame at least this against the reference, or the job fails
};

struct frame_report {
  int frame = 0;
  long long sent = 0, degenerate = 0, no_pixel = 0;  // triangles sent, and dropped by the host
  long long fragments = 0, written = 0, textured = 0;
  double psnr = 0;
  double csim_seconds = 0;
  bool views_match = true;
  std::vector<std::string> mismatches;
  std::uint64_t cycles = 0;                        // timed views only
  std::map<std::string, std::uint64_t> status;     // colour_top's status_* at done
  std::string limited_by;                          // "fill" or "setup"
};

struct scene_report {
  std::string name;
  std::vector<frame_report> frames;
  bool timed = false;
  nlohmann::json to_json(const job_options& o) const;
  nlohmann::json figures(const job_options& o) const;  // the benchmark's figures
  std::string summary(const job_options& o) const;
  std::string cycles_plot_svg() const;  // cycles per frame, split by limiting stage
};

scene_report run_scene(const host::scene& s, const job_options& o, const std::function<void(const std::string&)>& progress);

}  // namespace tailor::gv
