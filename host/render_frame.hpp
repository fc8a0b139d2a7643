// One frame of a scene through the host geometry and the untimed C-sim: the bit-accurate
// frame that every view of the rasteriser produces (what the board shows when the whole
// pipeline runs on the host).
#pragma once

#include <cstdint>
#include <vector>

#include "host/scene.hpp"

namespace tailor::host {

std::vector<std::uint16_t> render_frame(const scene& s, int frame);

}  // namespace tailor::host
