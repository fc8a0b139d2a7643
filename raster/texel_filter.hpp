// The texture filter: the four texels of a footprint blended per channel with exact integer
// weights, and sample_texel(), the sampled texel that every view of the sampler must give.
//
// With fx, fy the fractions (F bits) and s = 2^F, each channel is
//   c = floor((t00 (s - fx)(s - fy) + t10 fx (s - fy) + t01 (s - fx) fy + t11 fx fy + s^2 / 2) / s^2)
// the exact weighted mean rounded to nearest, ties up: within 1/2 of the real bilinear value.
// Nearest is the same sum with fx = fy = 0 (and all four texels the one under the sample), so
// it is that texel exactly.
#pragma once

#include <array>

#include "raster/texel.hpp"

namespace tailor::raster {

// The footprint's texels in the order 00, 10, 01, 11 (x then y; 1 is i1).
template <class D>
using texel_quad = std::array<rgba8<D>, 4>;

// `cut()` marks where the sampler's pipeline registers (after the products). An opaque
// format's alpha is 255 in every texel, so its mean is 255 without the four products. A texel
// marked `border` is the border colour, (0, 0, 0, 0): its weight is dropped from the sum, which
// blends black in by that weight (and an opaque format's alpha stays 255).
template <int F, class D, class Cut>
rgba8<D> blend(const texel_quad<D>& t, const hls::uint<F, D>& fx, const hls::uint<F, D>& fy, const std::array<hls::uint<1, D>, 4>& border,
               bool opaque, Cut&& cut) {
  using one = hls::constant<(1 << F)>;
  const auto wx0 = hls::name(hls::wrap<hls::uint<F + 1>>(one{} - fx), "wx0");
  const auto wy0 = hls::name(hls::wrap<hls::uint<F + 1>>(one{} - fy), "wy0");
  const hls::uint<F + 1, D> wx1 = fx, wy1 = fy;
  using weight = hls::uint<2 * F + 2, D>;
  const auto weighed = [&](const weight& w, int k, const char* name) { return hls::name(hls::select(border[k], weight(0), w), name); };
  const std::array<weight, 4> w{weighed(wx0 * wy0, 0, "w00"), weighed(wx1 * wy0, 1, "w10"), weighed(wx0 * wy1, 2, "w01"),
                                weighed(wx1 * wy1, 3, "w11")};
  auto channel = [&](auto field, const char* name) {
    const hls::scope c{name};
    std::array<hls::uint<2 * F + 10, D>, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = hls::name(field(t[k]) * w[k], "product_", k);
    return p;
  };
  const auto r = channel([](const rgba8<D>& x) { return x.r; }, "r");
  const auto g = channel([](const rgba8<D>& x) { return x.g; }, "g");
  const auto b = channel([](const rgba8<D>& x) { return x.b; }, "b");
  std::array<hls::uint<2 * F + 10, D>, 4> a{};
  if (!opaque) a = channel([](const rgba8<D>& x) { return x.a; }, "a");
  cut();
  auto mean = [&](const auto& p, const char* name) {
    const hls::scope c{name};
    const auto sum = hls::name(p[0] + p[1] + p[2] + p[3] + hls::constant<(1LL << (2 * F - 1))>{}, "sum");
    // The weights add up to s^2, so the mean of 8-bit channels is at most 255.
    return hls::name(hls::wrap<hls::uint<8>>(sum >> (2 * F)), "mean");
  };
  rgba8<D> out;
  out.r = mean(r, "r");
  out.g = mean(g, "g");
  out.b = mean(b, "b");
  out.a = opaque ? hls::uint<8, D>(255) : mean(a, "a");
  return out;
}

// The sampled texel of a request: `word_at(w)` is bank word w (a hls::uint<32>).
template <texel_format Fmt, int I, int F, class D, class WordAt>
rgba8<D> sample_texel(const sample_request<I, F, D>& s, WordAt&& word_at) {
  const auto p = footprint_of(s);
  texel_quad<D> t;
  for (int k = 0; k < 4; ++k) {
    const auto& x = (k & 1) ? p.x.i1 : p.x.i0;
    const auto& y = (k & 2) ? p.y.i1 : p.y.i0;
    const auto at = location_of<Fmt>(s.texture, texel_number(s.texture, x, y));
    t[k] = unpack_texel<Fmt>(texel_of_word<Fmt>(word_at(at.word), at.half));
  }
  return blend<F>(t, p.x.frac, p.y.frac, border_texels(p), Fmt == texel_format::rgb555, [] {});
}

}  // namespace tailor::raster
