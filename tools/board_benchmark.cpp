// The flow's infrared benchmark on the board's partition (board_benchmark.hpp).
#include "tools/board_benchmark.hpp"

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <stdexcept>

#include <fmt/format.h>

#include "board/link_protocol.hpp"
#include "board/video_mode.hpp"
#include "host/fill_commands.hpp"
#include "host/link.hpp"
#include "host/scene.hpp"
#include "tb/serial_fill_run.hpp"

namespace tailor::bitgen {

using json = nlohmann::json;

namespace {

json summary_of(const std::vector<double>& v) {
  if (v.empty()) return json::object();
  double sum = 0;
  for (double x : v) sum += x;
  return {{"mean", sum / static_cast<double>(v.size())},
          {"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())}};
}

}  // namespace

board_benchmark run_board_benchmark(int max_frames) {
  const auto scene = tailor::host::builtin_ir_flyby();
  board_benchmark b;
  b.frames = max_frames < 0 ? scene.frames : std::min(max_frames, scene.frames);
  for (int f = 0; f < b.frames; ++f) {
    const auto prepared = tailor::host::prepare_board_frame(scene, f);
    const auto r = tailor::tb::run_serial_fill(prepared.batches);
    if (r.frame != prepared.pixels) {
      throw std::runtime_error(fmt::format("tailor-bitgen: the serial fill's frame {} differs from the C-sim's", f));
    }
    b.pixels_checked += static_cast<long long>(r.frame.size());
    double bytes = 0;
    for (const auto& t : tailor::host::link::show_filled_frame(prepared.lists(), scene.sensor_seed, static_cast<std::uint16_t>(f), true)) {
      bytes += static_cast<double>(t.out.size());
    }
    b.fill_cycles.push_back(static_cast<double>(r.cycles));
    b.link_bytes.push_back(bytes);
    b.lists.push_back(static_cast<double>(prepared.batches.size()));
    if ((f + 1) % 10 == 0) std::cerr << fmt::format(" {}", f + 1) << std::flush;
  }
  return b;
}

json board_benchmark_report(const board_benchmark& bench, double fmax_mhz) {
  namespace cmd = tailor::board::link_command;
  using tailor::board::video_mode;
  const double sensor_cycles = static_cast<double>(cmd::sensor_cycles_per_pixel) * cmd::frame_pixels;
  const auto fill = summary_of(bench.fill_cycles);
  const auto bytes = summary_of(bench.link_bytes);
  const double mean_cycles = fill["mean"].get<double>() + sensor_cycles;
  const double worst_cycles = fill["max"].get<double>() + sensor_cycles;
  const double bytes_per_second = cmd::shipped_baud / 10;
  json report;
  report["partition"] = {
      {"in_the_fpga", {"host link", "span fill and shading: the serial fill, from the host's spans and triangles",
                       "command buffer, upload buffer and double-buffered frame buffers (the four SPRAMs)",
                       "sensor stage (blur, noise, 14 bits)", "video out, scaled 128x128 to 480x480"}},
      {"on_the_host", {"geometry", "setup", "span insertion (the C-sim, bit-identical to the RTL)"}},
      {"why", "setup and span insertion with the 6-lane fill need about ten times the UP5K's logic and DSPs (see "
              "large_fpgas); the serial fill puts every product of the fill through one multiplier"}};
  report["benchmark"] = {{"scene", "ir_flyby (built in)"},
                         {"frames", bench.frames},
                         {"pixels_checked_against_csim", bench.pixels_checked},
                         {"fill_cycles_per_frame", fill},
                         {"sensor_cycles_per_frame", sensor_cycles},
                         {"command_lists_per_frame", summary_of(bench.lists)},
                         {"fpga_cycles_per_frame_mean", mean_cycles},
                         {"fps_at_board_clock", {{"mean", cmd::board_clock_hz / mean_cycles}, {"worst", cmd::board_clock_hz / worst_cycles}}},
                         {"fps_at_fmax", {{"mean", fmax_mhz * 1e6 / mean_cycles}, {"worst", fmax_mhz * 1e6 / worst_cycles}}}};
  report["link"] = {{"kind", "UART 8N1 over the FTDI"},
                    {"baud", cmd::shipped_baud},
                    {"bytes_per_second", bytes_per_second},
                    {"bytes_per_frame_filled_on_the_board", bytes},
                    {"frames_per_second_filled_on_the_board", {{"mean", bytes_per_second / bytes["mean"].get<double>()},
                                                                {"worst", bytes_per_second / bytes["max"].get<double>()}}},
                    {"bytes_per_frame_uploaded_as_pixels", cmd::frame_bytes},
                    {"frames_per_second_uploaded_as_pixels", bytes_per_second / cmd::frame_bytes}};
  report["video"] = {{"mode", "640x480, 800x525 clocks"},
                     {"pixel_clock_mhz", cmd::board_clock_hz / 1e6},
                     {"refresh_hz", cmd::board_clock_hz / (video_mode::h_total * video_mode::v_total)},
                     {"frame_window", "480x480, 128x128 scaled by 3.75, centred"}};
  return report;
}

}  // namespace tailor::bitgen
