// The colour pipeline's per-pixel arithmetic, written once for the C-sim and the fill unit:
// a pixel's fragment from its plane values (Gouraud colour, perspective s, t, q and depth),
// the texture request from the divided coordinates, MODULATE, and the packed pixel.
#pragma once

#include <array>

#include "raster/perspective_divider.hpp"
#include "raster/pixel_packer.hpp"
#include "raster/shade.hpp"
#include "raster/texel.hpp"

namespace tailor::raster {

// Vertex attribute formats of the colour configurations (host/gv_to_fixed.cpp quantises to
// them): q = near/w with 24 fraction bits; colour channels 0..255 with 8 fraction bits; s and
// t = (u, v) q in texels with 12 fraction bits. A vertex's u is s / q, so its error is s's
// rounding over q: 2^-13 / q texels, a tenth of a texel at q = 1/800 (a horizon 800 near
// distances away). With 8 bits it was a texel at q = 1/256, and a minified texture picked
// other texels than GL near the horizon.
inline constexpr int colour_q_frac = 24, colour_channel_frac = 8, colour_st_frac = 12;

// The divider and the sampler of the colour configurations (S11.24 s and t, u and v S11.12,
// sampled as S10.8 texel coordinates).
using colour_divider = perspective_format_gv;
inline constexpr int colour_texel_int_bits = 10, colour_sample_frac = 8;

template <class D>
using rgb8 = std::array<hls::uint<8, D>, 3>;

// The texels of a colour configuration's texture bank: RGB555 beside 16-bit pixels (two a
// word), RGBA8888 beside 32-bit ones (one a word), so that texture and frame keep one precision.
template <class C>
inline constexpr texel_format colour_texel_format = C::pixel_format::slot_bits <= 16 ? texel_format::rgb555 : texel_format::rgba8888;

// What one pixel carries from the planes to the depth test and the colour write.
template <class C, class D>
struct colour_fragment {
  rgb8<D> colour;                                   // Gouraud, 8 bits a channel
  hls::sint<colour_divider::s_width, D> s, t;       // u q, v q
  hls::uint<colour_divider::q_width, D> q;          // near / w
  hls::uint<C::spec.depth_bits, D> depth;          // 1 - q: nearer is less
  HLS_FIELDS(colour, s, t, q, depth)
};

template <class C, class D>
colour_fragment<C, D> fragment_of(const attribute_values<C, D>& v) {
  static_assert(!attributes<C>::infrared, "fragment_of: a colour configuration");
  constexpr int F = formats<C>::F;
  using divider = colour_divider;
  colour_fragment<C, D> f;
  for (int k = 0; k < 3; ++k) {
    const hls::scope channel{attribute_name<C>(attr_red + k)};
    f.colour[static_cast<std::size_t>(k)] = hls::name(channel_from_fixed<8, colour_channel_frac>(v[attr_red + k]), "channel");
  }
  // s and t count texels in units of 2^-colour_st_frac: their raw integers, the bits below
  // the divider's fraction dropped (floor), are the divider's fixed-point s and t.
  constexpr int st_drop = F + colour_st_frac - divider::s_frac;
  static_assert(st_drop >= 0, "fragment_of: s and t have at least the divider's fraction bits");
  f.s = hls::name(hls::saturate<hls::sint<divider::s_width, D>>(hls::raw(v[attr_s]) >> st_drop), "s");
  f.t = hls::name(hls::saturate<hls::sint<divider::s_width, D>>(hls::raw(v[attr_t]) >> st_drop), "t");
  f.q = hls::name(hls::saturate<hls::uint<divider::q_width, D>>(hls::floor_int(v[attr_colour_q])), "q");
  const auto far = hls::name(hls::uint<divider::q_width + 1, D>(hls::constant<(1LL << divider::q_frac)>{}) - f.q, "far");
  constexpr int depth_bits = C::spec.depth_bits;
  static_assert(depth_bits <= divider::q_frac, "fragment_of: the depth is q's fraction bits, or fewer");
  f.depth = hls::name(hls::saturate<hls::uint<depth_bits, D>>(far >> (divider::q_frac - depth_bits)), "depth");
  return f;
}

// The divider's sample: s, t and q, and whether the texture repeats on each axis (a quotient
// beyond u's range then wraps, which keeps the texel, where clamping saturates it).
template <class D>
perspective_sample<colour_divider::s_width, colour_divider::q_frac, D> divide_request(const hls::sint<colour_divider::s_width, D>& s,
                                                                                     const hls::sint<colour_divider::s_width, D>& t,
                                                                                     const hls::uint<colour_divider::q_width, D>& q,
                                                                                     const texture_descriptor<D>& texture) {
  using namespace hls::literals;
  perspective_sample<colour_divider::s_width, colour_divider::q_frac, D> in;
  in.s = s;
  in.t = t;
  in.q = q;
  in.repeat_u = hls::name(texture.clamp_u == 0_c, "repeat_u");
  in.repeat_v = hls::name(texture.clamp_v == 0_c, "repeat_v");
  return in;
}

// The sampler's request from the divided texel coordinates, to its 8 fraction bits: wrapped
// to its S10.8 range on an axis that repeats (2048 texels, a multiple of every side, so the
// texel is the same), saturated on one that clamps. A nearest texel is the one that holds u
// (the bits below dropped: floor), so that u's 12 bits decide it; bilinear weights round to
// nearest.
template <class D>
sample_request<colour_texel_int_bits, colour_sample_frac, D> texture_request(const texel_coords<colour_divider::uv_width, D>& uv,
                                                                             const texture_descriptor<D>& texture) {
  using coordinate = texel_coordinate<colour_texel_int_bits, colour_sample_frac, D>;
  constexpr int width = 1 + colour_texel_int_bits + colour_sample_frac;
  constexpr int drop = colour_divider::uv_frac - colour_sample_frac;
  static_assert(drop >= 1, "texture_request: u and v have more fraction bits than the sampler");
  using uv_raw = hls::sint<colour_divider::uv_width, D>;
  static_assert(colour_texel_int_bits + 1 >= max_log2_side, "texture_request: the wrapped range (2^(I + 1) texels) is a multiple of the largest side");
  static_assert(colour_divider::uv_width - colour_divider::uv_frac >= colour_texel_int_bits + 1,
                "texture_request: the divider's wrapped range (2^(UW - UF) texels) is a multiple of the sampler's");
  using sampled_raw = hls::sint<width, D>;
  auto to_sampler = [&](const uv_raw& x, const hls::uint<1, D>& clamp, const char* what) {
    const hls::scope named{what};
    const auto floored = hls::name(x >> drop, "floored");
    const auto rounded = hls::name((x + hls::constant<(1 << (drop - 1))>{}) >> drop, "rounded");
    const auto sampled = hls::name(hls::select(texture.bilinear, rounded, floored), "sampled");
    return coordinate::from_raw_int(hls::select(clamp, hls::saturate<sampled_raw>(sampled), hls::wrap<sampled_raw>(sampled)));
  };
  sample_request<colour_texel_int_bits, colour_sample_frac, D> req;
  req.u = to_sampler(uv.u, texture.clamp_u, "u");
  req.v = to_sampler(uv.v, texture.clamp_v, "v");
  req.texture = texture;
  return req;
}

// GL_MODULATE: c (t + 1) / 256 per channel.
template <class D>
rgb8<D> modulate(const rgb8<D>& colour, const rgba8<D>& texel) {
  const rgb8<D> t{texel.r, texel.g, texel.b};
  rgb8<D> out;
  for (std::size_t k = 0; k < 3; ++k) {
    out[k] = hls::name(hls::wrap<hls::uint<8, D>>((colour[k] * (t[k] + hls::uint<1, D>(1))) >> 8), "modulated");
  }
  return out;
}

// An 8-bit colour in the configuration's RGB(A) pixel format, each channel rounded to its
// bits (an 8-bit channel as it is); alpha, where the format has it, is opaque.
template <class C, class D>
pixel<typename C::pixel_format, D> colour_pixel(const rgb8<D>& c) {
  using P = typename C::pixel_format;
  static_assert(P::kind != pixel_kind::grey && P::channel_bits[0] <= 8 && P::channel_bits[1] <= 8 && P::channel_bits[2] <= 8,
                "colour_pixel: RGB or RGBA pixels of at most 8 bits a channel");
  pixel<P, D> p;
  p.r = channel_from_fixed<P::channel_bits[0], 8 - P::channel_bits[0]>(c[0]);
  p.g = channel_from_fixed<P::channel_bits[1], 8 - P::channel_bits[1]>(c[1]);
  p.b = channel_from_fixed<P::channel_bits[2], 8 - P::channel_bits[2]>(c[2]);
  if constexpr (P::kind == pixel_kind::rgba) p.a = hls::uint<P::channel_bits[3], D>(hls::constant<(1 << P::channel_bits[3]) - 1>{});
  return p;
}

}  // namespace tailor::raster
