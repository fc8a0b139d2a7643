// From the host's floating-point screen triangles to the rasteriser's fixed-point frame job
// (the quantisation that crosses the hardware/software boundary), and texture placement.
#pragma once

#include "host/geometry.hpp"
#include "raster/frame.hpp"

namespace tailor::host {

struct texture_placement {
  std::uint32_t base = 0x40000;         // first word of the textures in bank M0
  std::vector<std::uint32_t> words;     // packed textures, four texels a word
  std::vector<std::uint32_t> start;     // first word of each scene texture
};

texture_placement place_textures(const scene& s, std::uint32_t base = 0x40000);

// 8-bit texels as texture-bank words appended to `words`: four a word, the first in the low byte.
void append_texel_words(const std::uint8_t* texels, std::size_t count, std::vector<std::uint32_t>& words);

struct quantise_stats {
  long long degenerate = 0;  // no area once the vertices are on the sub-pixel grid
};

raster::frame_job<raster::ir_config> to_fixed(const scene& s, const frame_geometry& g, const texture_placement& t,
                                              quantise_stats& stats);

}  // namespace tailor::host
