// The flow's infrared benchmark on the board's partition: the fly-by's frames through the
// host's C-sim, the serial fill's cycle model and the link, and what they make of fps.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

namespace tailor::bitgen {

// For each fly-by frame the host's C-sim (geometry, setup, span insertion) makes the fill's
// command lists, the serial fill's cycle model fills the frame from them (checked against the
// C-sim), and the link carries them.
struct board_benchmark {
  int frames = 0;
  std::vector<double> fill_cycles, link_bytes, lists;
  long long pixels_checked = 0;
};

// The first `max_frames` frames (all of them when negative); throws if a frame differs.
board_benchmark run_board_benchmark(int max_frames);

// The report's sections on the benchmark (docs/bitgen.md): partition, benchmark (fps at the
// board's clock and at `fmax_mhz`), link and video.
nlohmann::json board_benchmark_report(const board_benchmark& bench, double fmax_mhz);

}  // namespace tailor::bitgen
