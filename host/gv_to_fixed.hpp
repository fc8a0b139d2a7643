// Quantisation of the geometric visualisation's window triangles to a colour configuration's
// vertex formats, and its textures to texel words of the texture bank (RGB555 or RGBA8888).
#pragma once

#include <cstdint>
#include <vector>

#include "host/gv_geometry.hpp"
#include "host/image.hpp"
#include "raster/colour_csim.hpp"

namespace tailor::host {

// The scene's textures in the texture bank from word 0, in the configuration's texel format
// (raster::colour_texel_format: RGB555 two texels a word, or RGBA8888 one), rows one after
// another; start[i] is texture i's first word.
struct gv_texture_placement {
  std::vector<std::uint32_t> words;
  std::vector<std::uint32_t> start;
};
template <class C = raster::gv_config>
gv_texture_placement place_gv_textures(const scene& s);

// Words of a texture of width x height texels in the configuration's texel format.
template <class C = raster::gv_config>
std::size_t gv_texture_word_count(int width, int height);

// A texture's RGBA texels (row-major) as words of the configuration's texel format, appended to `words`.
template <class C = raster::gv_config>
void append_gv_texture_words(const std::uint8_t* rgba, int width, int height, std::vector<std::uint32_t>& words);

struct gv_quantise_stats {
  long long degenerate = 0;  // no area on the sub-pixel grid: dropped
  long long no_pixel = 0;    // no pixel centre in its bounds: covers nothing, not sent
};

// Where a triangle's texture is in the texture bank: its first word and its size in texels
// (powers of two).
struct gv_texture_ref {
  std::uint32_t base = 0;
  int width = 0, height = 0;
};

// One window triangle in the pipeline's vertex formats, into `out` (whose every field is
// written); false, and counted, for a triangle that is not sent (see to_fixed_gv).
template <class C>
bool quantise_gv_triangle(const window_triangle& tri, const gv_texture_ref* texture, raster::input_triangle<C, hls::value_domain>& out,
                          gv_quantise_stats& stats, bool send_empty = false);

// `send_empty`: keep the triangles that cover no pixel centre (to show that dropping them
// changes no pixel).
template <class C = raster::gv_config>
raster::colour_frame_job<C> to_fixed_gv(const scene& s, const window_frame& w, const gv_texture_placement& t, gv_quantise_stats& stats,
                                        bool send_empty = false);

// A channel of `bits` bits widened to 8 by bit replication (5 bits: 0 -> 0, 31 -> 255; 8 bits as it is).
inline std::uint8_t widen_channel(std::uint64_t c, int bits) {
  std::uint64_t out = c;
  int have = bits;
  for (; have < 8; have += bits) out = (out << bits) | c;
  return static_cast<std::uint8_t>(out >> (have - 8));
}

// A colour bank's words as an 8-bit RGB image (narrower channels widened by bit replication).
template <class C>
rgb_image image_of_frame(const std::vector<std::uint32_t>& words) {
  using P = typename C::pixel_format;
  rgb_image img{C::width, C::height, std::vector<std::uint8_t>(3 * static_cast<std::size_t>(C::width) * C::height)};
  auto widen = [](std::uint64_t c, int bits) { return widen_channel(c, bits); };
  for (int y = 0; y < C::height; ++y) {
    for (int x = 0; x < C::width; ++x) {
      const auto word = words[static_cast<std::size_t>(y * C::width + x) / P::pixels_per_word];
      const auto px = raster::unpack_word<P>(word)[static_cast<std::size_t>(x % P::pixels_per_word)];
      auto* out = img.at(x, y);
      out[0] = widen(px.r.to_uint64(), P::channel_bits[0]);
      out[1] = widen(px.g.to_uint64(), P::channel_bits[1]);
      out[2] = widen(px.b.to_uint64(), P::channel_bits[2]);
    }
  }
  return img;
}

}  // namespace tailor::host
