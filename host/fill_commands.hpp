// The serial fill's command lists (raster/serial_fill_unit.hpp, docs/board.md): a frame's
// visible spans, the triangles they show and the textures those read, laid out for the
// board's 16-bit command buffer; a frame that does not fit is split into bands of whole
// lines, each a list of its own, so nothing is dropped.
#pragma once

#include <cstdint>
#include <vector>

#include "host/scene.hpp"
#include "raster/csim.hpp"

namespace tailor::host {

struct fill_batch {
  std::vector<std::uint16_t> words;  // the command buffer from word 0
  int first_line = 0, last_line = 0;  // inclusive
  int spans = 0, triangles = 0;       // triangles: records in the list (renumbered from 0)
  bool textures = false;              // the textures are in the list (a triangle is textured)
};

// The lists for a frame that `rendered` has just rendered from `job` (its records and
// span databases); `capacity` words of command buffer (the board's SPRAM: 16384).
std::vector<fill_batch> fill_batches(const raster::frame_job<raster::ir_config>& job,
                                     const raster::csim<raster::ir_config>& rendered, int capacity = 1 << 14);

// A scene's frame prepared for the board: the C-sim's pixels (what the board's fill must
// write) and the command lists that make them.
struct board_frame {
  std::vector<std::uint16_t> pixels;
  std::vector<fill_batch> batches;
  std::vector<std::vector<std::uint16_t>> lists() const;  // each batch's words
};
board_frame prepare_board_frame(const scene& s, int frame, int capacity = 1 << 14);

}  // namespace tailor::host
