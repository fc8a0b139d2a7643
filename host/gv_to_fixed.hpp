// Quantisation of the geometric visualisation's window triangles to the colour pipeline's
// vertex formats, and its textures to RGB555 words of the texture bank.
#pragma once

#include <cstdint>
#include <vector>

#include "host/gv_geometry.hpp"
#include "raster/colour_csim.hpp"

namespace tailor::host {

// The scene's textures in the texture bank from word 0, RGB555 two texels a word, rows one
// after another; start[i] is texture i's first word.
struct gv_texture_placement {
  std::vector<std::uint32_t> words;
  std::vector<std::uint32_t> start;
};
gv_texture_placement place_gv_textures(const scene& s);

struct gv_quantise_stats {
  long long degenerate = 0;  // no area on the sub-pixel grid: dropped
};

raster::colour_frame_job<raster::gv_config> to_fixed_gv(const scene& s, const window_frame& w, const gv_texture_placement& t,
                                                        gv_quantise_stats& stats);

}  // namespace tailor::host
