// Quantisation of screen triangles: round to nearest, clamp to each format's range.
#include "host/to_fixed.hpp"

#include <algorithm>
#include <cmath>

#include "host/quantise.hpp"

namespace tailor::host {

namespace {

using C = raster::ir_config;
using V = hls::value_domain;
using counts = raster::counts<C, V>;
constexpr long long max_counts = (1LL << C::pixel_bits) - 1;


}  // namespace

texture_placement place_textures(const scene& s, std::uint32_t base) {
  texture_placement p;
  p.base = base;
  for (const auto& t : s.textures) {
    p.start.push_back(base + static_cast<std::uint32_t>(p.words.size()));
    append_texel_words(t.texels.data(), t.texels.size(), p.words);
  }
  return p;
}

void append_texel_words(const std::uint8_t* texels, std::size_t count, std::vector<std::uint32_t>& words) {
  for (std::size_t i = 0; i < count; i += 4) {
    std::uint32_t w = 0;
    for (std::size_t b = 0; b < 4 && i + b < count; ++b) w |= static_cast<std::uint32_t>(texels[i + b]) << (8 * b);
    words.push_back(w);
  }
}

raster::frame_job<C> to_fixed(const scene& s, const frame_geometry& g, const texture_placement& t, quantise_stats& stats) {
  raster::frame_job<C> job;
  job.texture_base = t.base;
  job.texture_words = t.words;
  job.constants.sky = counts(round_clamp(g.sky, 0, max_counts));
  job.constants.atmosphere = counts(round_clamp(g.atmosphere, 0, max_counts));
  job.constants.tau_far = hls::uint<11>(round_clamp(g.tau_far * 1024, 0, 1024));
  job.constants.tau_slope = hls::uint<24>(round_clamp(g.tau_slope * 1024, 0, (1 << 24) - 1));
  constexpr long long r_max = (1LL << (raster::formats<C>::r - 1)) - 1;
  for (const auto& tri : g.triangles) {
    raster::input_triangle<C, V> f;
    double u_offset = 0, v_offset = 0;
    if (tri.texture >= 0) {
      // Repeat textures: move u and v near zero by whole texture sizes.
      const auto& tex = s.textures[static_cast<std::size_t>(tri.texture)];
      const double umin = std::min({tri.v[0].u, tri.v[1].u, tri.v[2].u});
      const double vmin = std::min({tri.v[0].v, tri.v[1].v, tri.v[2].v});
      u_offset = std::floor(umin / tex.width) * tex.width;
      v_offset = std::floor(vmin / tex.height) * tex.height;
      f.shading.textured = hls::uint<1>(1);
      f.shading.tex_log2_width = hls::uint<4>(log2_of(tex.width));
      f.shading.tex_log2_height = hls::uint<4>(log2_of(tex.height));
      f.shading.tex_base = hls::uint<20>(t.start[static_cast<std::size_t>(tri.texture)]);
    }
    f.shading.heat = counts(round_clamp(tri.heat, 0, max_counts));
    raster::tri_vertex<C, V>* out[3] = {&f.v0, &f.v1, &f.v2};
    long long sx[3], sy[3];
    for (int k = 0; k < 3; ++k) {
      const auto& v = tri.v[k];
      auto& o = *out[k];
      sx[k] = subpixels<C>(v.x);
      sy[k] = subpixels<C>(v.y);
      o.x = hls::sint<C::coord_bits>(sx[k]);
      o.y = hls::sint<C::coord_bits>(sy[k]);
      o.a[raster::attr_q] = hls::sint<raster::attribute_width>(round_clamp(v.q * 16777216.0, 0, (1 << 24) - 1));
      o.a[raster::attr_intensity] = hls::sint<raster::attribute_width>(round_clamp(v.intensity, 0, max_counts));
      o.a[raster::attr_u] = hls::sint<raster::attribute_width>(round_clamp((v.u - u_offset) * (1 << raster::formats<C>::uv_frac), -(1 << 17), (1 << 17) - 1));
      o.a[raster::attr_v] = hls::sint<raster::attribute_width>(round_clamp((v.v - v_offset) * (1 << raster::formats<C>::uv_frac), -(1 << 17), (1 << 17) - 1));
      o.a[raster::attr_rx] = hls::sint<raster::attribute_width>(round_clamp(v.r.x * 4096, -r_max - 1, r_max));
      o.a[raster::attr_ry] = hls::sint<raster::attribute_width>(round_clamp(v.r.y * 4096, -r_max - 1, r_max));
      o.a[raster::attr_rz] = hls::sint<raster::attribute_width>(round_clamp(v.r.z * 4096, -r_max - 1, r_max));
    }
    if (subpixel_twice_area(sx, sy) <= 0) {
      ++stats.degenerate;
      continue;
    }
    job.triangles.push_back(f);
  }
  return job;
}

}  // namespace tailor::host
