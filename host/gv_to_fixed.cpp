// Quantisation of gv window triangles: round to nearest, clamp to each format's range.
#include "host/gv_to_fixed.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "host/quantise.hpp"
#include "host/snapped_planes.hpp"

namespace tailor::host {

namespace {

using V = hls::value_domain;
using rgb555 = raster::rgb555;

// An RGB555 texel (x1r5g5b5, as the frame's RGB555 pixels), each channel rounded to 5 bits.
raster::pixel<rgb555, V> rgb555_texel(const std::uint8_t* rgba) {
  raster::pixel<rgb555, V> p;
  p.r = raster::channel_from_fixed<5, 3>(hls::uint<8, V>(rgba[0]));
  p.g = raster::channel_from_fixed<5, 3>(hls::uint<8, V>(rgba[1]));
  p.b = raster::channel_from_fixed<5, 3>(hls::uint<8, V>(rgba[2]));
  return p;
}

}  // namespace

template <class C>
std::size_t gv_texture_word_count(int width, int height) {
  const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  return raster::colour_texel_format<C> == raster::texel_format::rgb555 ? (texels + 1) / 2 : texels;
}

template <class C>
void append_gv_texture_words(const std::uint8_t* rgba, int width, int height, std::vector<std::uint32_t>& words) {
  const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if constexpr (raster::colour_texel_format<C> == raster::texel_format::rgb555) {
    for (std::size_t n = 0; n < texels; n += 2) {
      const auto second = n + 1 < texels ? rgb555_texel(&rgba[4 * (n + 1)]) : raster::pixel<rgb555, V>{};
      words.push_back(
          static_cast<std::uint32_t>(raster::pack_word<rgb555>(raster::word_pixels<rgb555, V>{rgb555_texel(&rgba[4 * n]), second}).to_uint64()));
    }
  } else {
    // RGBA8888 (raster/texel.hpp): red in bits 7:0 up to alpha in 31:24.
    for (std::size_t n = 0; n < texels; ++n) {
      const std::uint8_t* t = &rgba[4 * n];
      words.push_back(static_cast<std::uint32_t>(t[0]) | static_cast<std::uint32_t>(t[1]) << 8 | static_cast<std::uint32_t>(t[2]) << 16 |
                      static_cast<std::uint32_t>(t[3]) << 24);
    }
  }
}

template <class C>
gv_texture_placement place_gv_textures(const scene& s) {
  gv_texture_placement p;
  for (const auto& t : s.textures) {
    p.start.push_back(static_cast<std::uint32_t>(p.words.size()));
    append_gv_texture_words<C>(t.rgba.data(), t.width, t.height, p.words);
  }
  if (p.words.size() > static_cast<std::size_t>(raster::bank_words)) {
    throw std::length_error("the scene's textures take " + std::to_string(p.words.size()) + " words, more than the texture bank's " +
                            std::to_string(raster::bank_words));
  }
  return p;
}

template <class C>
bool quantise_gv_triangle(const window_triangle& tri, const gv_texture_ref* texture, raster::input_triangle<C, V>& f,
                          gv_quantise_stats& stats, bool send_empty) {
  constexpr long long attribute_max = (1LL << (raster::attribute_width - 1)) - 1;
  constexpr double q_unit = 1 << raster::colour_q_frac;
  constexpr double channel_unit = 255.0 * (1 << raster::colour_channel_frac);
  constexpr double st_unit = 1 << raster::colour_st_frac;
  // Every vertex field is written below, and the shading is reset (a new triangle each time
  // would be cleared in full).
  f.shading = raster::triangle_shading<C, V>{};
  double u_offset = 0, v_offset = 0;
  if (texture != nullptr) {
    // Repeat: move u and v near zero by whole texture sizes (the u q, v q planes shift by
    // the same multiple of q). Clamp keeps them where they are.
    double umin = 1e300, vmin = 1e300;
    for (const auto& v : tri.v) umin = std::min(umin, v.uv_q.x / v.q), vmin = std::min(vmin, v.uv_q.y / v.q);
    if (tri.wrap == texture_wrap::repeat) u_offset = std::floor(umin / texture->width) * texture->width;
    if (tri.wrap_v == texture_wrap::repeat) v_offset = std::floor(vmin / texture->height) * texture->height;
    f.shading.textured = hls::uint<1>(1);
    f.shading.texture.base = hls::uint<raster::texture_word_bits>(texture->base);
    f.shading.texture.log2_width = hls::uint<4>(log2_of(texture->width));
    f.shading.texture.log2_height = hls::uint<4>(log2_of(texture->height));
    f.shading.texture.clamp_u = hls::uint<1>(tri.wrap != texture_wrap::repeat ? 1 : 0);
    f.shading.texture.clamp_v = hls::uint<1>(tri.wrap_v != texture_wrap::repeat ? 1 : 0);
    f.shading.texture.border_u = hls::uint<1>(tri.wrap == texture_wrap::border ? 1 : 0);
    f.shading.texture.border_v = hls::uint<1>(tri.wrap_v == texture_wrap::border ? 1 : 0);
    f.shading.texture.bilinear = hls::uint<1>(tri.filter == texture_filter::bilinear ? 1 : 0);
  }
  raster::tri_vertex<C, V>* out[3] = {&f.v0, &f.v1, &f.v2};
  long long sx[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    sx[k] = subpixels<C>(tri.v[k].x);
    sy[k] = subpixels<C>(tri.v[k].y);
  }
  const long long twice_area = subpixel_twice_area(sx, sy);
  const snapped_planes planes(tri, sx, sy, twice_area, 1 << C::subpixel_bits);
  const auto q = planes.at([](const window_vertex& w) { return w.q; });
  const std::array<std::array<double, 3>, 3> colour{planes.at([](const window_vertex& w) { return w.colour.r; }),
                                                    planes.at([](const window_vertex& w) { return w.colour.g; }),
                                                    planes.at([](const window_vertex& w) { return w.colour.b; })};
  const auto s = planes.at([&](const window_vertex& w) { return w.uv_q.x - u_offset * w.q; });
  const auto t = planes.at([&](const window_vertex& w) { return w.uv_q.y - v_offset * w.q; });
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    auto& o = *out[k];
    o.x = hls::sint<C::coord_bits>(sx[k]);
    o.y = hls::sint<C::coord_bits>(sy[k]);
    auto attribute = [&](int a, double value, long long lo, long long hi) {
      o.a[static_cast<std::size_t>(a)] = hls::sint<raster::attribute_width>(round_clamp(value, lo, hi));
    };
    attribute(raster::attr_colour_q, q[i] * q_unit, 0, 1LL << raster::colour_q_frac);
    for (std::size_t c = 0; c < 3; ++c) {
      attribute(raster::attr_red + static_cast<int>(c), colour[c][i] * channel_unit, 0, static_cast<long long>(channel_unit));
    }
    attribute(raster::attr_s, s[i] * st_unit, -attribute_max - 1, attribute_max);
    attribute(raster::attr_t, t[i] * st_unit, -attribute_max - 1, attribute_max);
  }
  if (twice_area <= 0) {
    ++stats.degenerate;
    return false;
  }
  if (!bounds_hold_a_pixel_centre<C>(sx, sy)) {
    ++stats.no_pixel;
    if (!send_empty) return false;
  }
  return true;
}

template <class C>
raster::colour_frame_job<C> to_fixed_gv(const scene& s, const window_frame& w, const gv_texture_placement& t,
                                        gv_quantise_stats& stats, bool send_empty) {
  raster::colour_frame_job<C> job;
  job.texture_words = t.words;
  for (int k = 0; k < 3; ++k) job.background[static_cast<std::size_t>(k)] = static_cast<int>(round_clamp(s.background[k] * 255, 0, 255));
  raster::input_triangle<C, V> f;
  for (const auto& tri : w.triangles) {
    gv_texture_ref ref;
    if (tri.texture >= 0) {
      const auto& tex = s.textures[static_cast<std::size_t>(tri.texture)];
      ref = {t.start[static_cast<std::size_t>(tri.texture)], tex.width, tex.height};
    }
    if (quantise_gv_triangle(tri, tri.texture >= 0 ? &ref : nullptr, f, stats, send_empty)) job.triangles.push_back(f);
  }
  return job;
}

// The colour configurations.
#define TAILOR_GV_TO_FIXED(C)                                                                                                  \
  template std::size_t gv_texture_word_count<C>(int, int);                                                                      \
  template void append_gv_texture_words<C>(const std::uint8_t*, int, int, std::vector<std::uint32_t>&);                          \
  template gv_texture_placement place_gv_textures<C>(const scene&);                                                             \
  template bool quantise_gv_triangle<C>(const window_triangle&, const gv_texture_ref*, raster::input_triangle<C, V>&,           \
                                        gv_quantise_stats&, bool);                                                              \
  template raster::colour_frame_job<C> to_fixed_gv<C>(const scene&, const window_frame&, const gv_texture_placement&,           \
                                                      gv_quantise_stats&, bool);
TAILOR_GV_TO_FIXED(raster::gv_config)
TAILOR_GV_TO_FIXED(raster::gv32_config)
#undef TAILOR_GV_TO_FIXED

}  // namespace tailor::host
