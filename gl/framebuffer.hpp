// The frame read back from the board: into the OSMesa buffer, for glReadPixels, and the depth
// buffer for OSMesaGetDepthBuffer.
#pragma once

#include <array>
#include <cstdint>

#include "gl/context.hpp"

namespace tailor::gl {

// Pixel (x, y) of the window (GL's rows: 0 at the bottom) as 8-bit RGB, from the frame's
// pixels by bit replication.
std::array<std::uint8_t, 3> window_pixel(const context& c, const frame_words& frame, int x, int y);

// Sends the batch and writes the frame into the buffer made current, in its format.
void write_back(context& c);
// The depth buffer as 16-bit values into c.depth_copy (0xffff where the view cannot read it).
void read_depth(context& c);

}  // namespace tailor::gl
