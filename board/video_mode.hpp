// The display format of the board's video out: 640x480 at 60 Hz (800x525 clocks a frame,
// negative syncs), the 128x128 frame shown scaled up to a centred 480x480 window.
#pragma once

#include "raster/config.hpp"

namespace tailor::board {

struct video_mode {
  static constexpr int width = 640, height = 480;
  static constexpr int h_total = 800, h_sync_start = 656, h_sync_end = 752;  // front porch 16, sync 96
  static constexpr int v_total = 525, v_sync_start = 490, v_sync_end = 492;  // front porch 10, sync 2
  static constexpr double pixel_mhz = 25.175;                                 // the standard's clock
  // The scaled frame: source pixel (sx, sy) = (floor((x - left) * 128 / 480), floor(y * 128 / 480)).
  static constexpr int window = 480;
  static constexpr int left = (width - window) / 2;  // 80
  static constexpr int frame_side = raster::ir_config::width;  // the infrared frame the board shows
  static_assert(raster::ir_config::width == raster::ir_config::height, "the board shows a square frame");
  static constexpr int pixel_addr_bits = hls::clog2(frame_side * frame_side);
};

}  // namespace tailor::board
