// The infrared job: render a scene's frames in the chosen views and partitions, check that
// they agree bit for bit, measure them against the floating-point reference, and report.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "host/scene.hpp"

namespace tailor::ir {

struct job_options {
  std::string out_dir = "out/ir";
  int first_frame = 0;
  int frame_count = -1;          // -1: every frame of the scene
  bool cycle_model = true;       // run the cycle model (value domain of the blocks)
  bool rtl = true;               // run the Verilated RTL
  int netlist_every = 0;         // also interpret the netlist every n-th frame (0: never)
  bool host_partition = true;    // also run with setup and span insertion on the host
  bool serial_setup = false;     // the top with the serial setup unit
  bool write_frames = true;      // PNGs of every frame (bit-accurate, sensor, reference)
  double clock_mhz = 40;         // the paper's clock, for frame rates
};

struct frame_report {
  int frame = 0;
  long long triangles = 0, spans = 0, spans_dropped = 0, visible_spans = 0, pixels = 0, textured_pixels = 0;
  long long db_peak = 0;
  long long cycles = 0, build_cycles = 0, fill_cycles = 0;
  std::map<std::string, long long> stage_cycles;  // "setup_busy" ...
  double psnr = 0;
  std::string frame_hash;  // of the bit-accurate frame (frame_record.hpp)
  bool views_match = true;
  std::vector<std::string> mismatches;  // which views differed
  long long words_to_board_hardware = 0, words_to_board_host = 0, texture_words = 0;
  long long dma_cycles = 0;
  nlohmann::json geometry;
};

struct scene_report {
  std::string name;
  std::vector<frame_report> frames;
  bool timed = false;                 // a timed view (cycle model or RTL) ran: cycle figures exist
  long long scene_triangles = 0;      // in the scene's meshes
  long long degenerate_faces = 0;     // faces of its OBJ files with no area, skipped at load
  nlohmann::json to_json(const job_options& o) const;
  std::string summary(const job_options& o) const;
};

// Runs the job on one scene; `progress` receives a line per frame.
scene_report run_scene(const host::scene& s, const job_options& o, const std::function<void(const std::string&)>& progress);

}  // namespace tailor::ir
