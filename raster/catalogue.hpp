// Registers the rasteriser's blocks (units and tops of the shipped configurations).
#pragma once

#include "hls/registry.hpp"

namespace tailor::raster {

void register_blocks(hls::registry& r);

}  // namespace tailor::raster
