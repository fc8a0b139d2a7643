// The perspective divider: texel coordinates u = s/q, v = t/q per pixel, pipelined, from one
// reciprocal of q (normalisation, linear estimate, three Newton-Raphson iterations) and two products.
//
// Perspective-correct texturing interpolates s = u/w, t = v/w and q = 1/w (scaled: near/w)
// linearly in screen space, and divides per pixel. perspective_divide() is that division,
// written once: the untimed C-sim calls it, and perspective_divider runs it as a pipeline.
//
// Arithmetic: q = m 2^-z exactly (normalise29 on q widened to 29 bits), r ~ 2^58 / m as the
// setup computes it (raster/reciprocal.hpp), and u = s r 2^(z - 58), aligned to u's fraction
// bits and rounded to nearest from the exact product s r (its ties up), so the error is the
// rounding plus |u| times r's relative error (below 2^-28, tests/raster/perspective_test.cpp).
// A tie of the quotient itself may go either way: r falls short of 1/m or passes it a little.
//
// Policies (docs/raster.md, "Perspective divider"):
// - out of range: on an axis that repeats, u is kept modulo the output's range (its low UW
//   bits, 2^(UW - UF) texels: a multiple of every power-of-two side it can address, so the
//   texel is the same); on one that clamps, the quotient saturates to its largest or smallest
//   value;
// - q = 0: the limit of s/q as q falls to 0, the largest value for s > 0 and the smallest for
//   s < 0; s = 0 gives 0.
#pragma once

#include <string>

#include "raster/reciprocal.hpp"

namespace tailor::raster {

// Signed s and t with SW bits, SF of them fraction; unsigned q with QF fraction bits and one
// integer bit (q in (0, 1] as near/w is; q up to 2 - 2^-QF divides as well); and whether u
// and v repeat (a quotient out of range wraps) or clamp (it saturates).
template <int SW, int QF, class D>
struct perspective_sample {
  hls::sint<SW, D> s, t;
  hls::uint<QF + 1, D> q;
  hls::uint<1, D> repeat_u, repeat_v;
  HLS_FIELDS(s, t, q, repeat_u, repeat_v)
};

// Signed texel coordinates with UW bits, their fraction bits given by the format.
template <int UW, class D>
struct texel_coords {
  hls::sint<UW, D> u, v;
  HLS_FIELDS(u, v)
};

template <int SW, int SF, int QF, int UW, int UF>
struct perspective_format {
  static constexpr int s_width = SW, s_frac = SF, q_frac = QF, q_width = QF + 1, uv_width = UW, uv_frac = UF;
  static_assert(QF >= 1 && QF <= 28, "perspective_format: q's bits must fit normalise29's 29-bit mantissa");
  // U = S r 2^-(sh) with sh = 58 + SF - QF - UF - z and z in [28 - QF, 28]: the product is
  // shifted by fixed_shift + (28 - z) and one more bit that rounds.
  static constexpr int fixed_shift = 29 + SF - QF - UF;
  static_assert(fixed_shift >= 0, "perspective_format: u has more fraction bits than s/q can give");
  static constexpr int shift_bits = hls::clog2(QF + 1);
  static constexpr int product_width = SW + 32;
  static constexpr int aligned_width = product_width - fixed_shift;
  static_assert(aligned_width >= 2 && product_width <= hls::max_width, "perspective_format: s is too narrow or too wide");
  static_assert(UW >= 2 && UW <= 29, "perspective_format: u and v must have 2 to 29 bits (beyond, r's error passes an ulp)");
  // |u - clamp(s/q)| in ulps of u: 1/2 for the rounding, plus r's relative error (< 2^-28)
  // times the largest |u| (2^(UW - 1) ulps).
  static constexpr int error_exponent = UW - 29;  // the bound is 0.5 + 2^error_exponent ulp
  static constexpr double error_bound_ulps = 0.5 + 1.0 / static_cast<double>(1ull << (29 - UW));
};

// Pipeline stages of perspective_divide(): normalise, estimate, three iterations of two
// products, the products s r and t r, align and round; the result is registered.
inline constexpr int perspective_divider_stages = 10;

// u = s/q and v = t/q in F's formats. `cut()` runs between the stages (a pipeline stage in
// perspective_divider) and once after the last; the C-sim passes nothing.
template <class F, class D, class Cut>
texel_coords<F::uv_width, D> perspective_divide(const perspective_sample<F::s_width, F::q_frac, D>& in, Cut&& cut) {
  using namespace hls::literals;
  using bit = hls::uint<1, D>;
  using uv = hls::sint<F::uv_width, D>;
  auto product = [](const auto& a, const auto& b) { return a * b; };

  hls::uint<29, D> m;
  hls::sint<8, D> z;
  detail::normalise29(hls::uint<29, D>(in.q), m, z, "q");
  hls::name(m, "q_mantissa");
  hls::name(z, "q_exponent");
  // The product's shift past fixed_shift, here where z is made: it crosses the stages narrower.
  const auto align = hls::name(hls::wrap<hls::uint<F::shift_bits>>(28_c - z), "align");
  const bit q_zero = hls::name(in.q == 0_c, "q_zero");
  cut();
  auto r = hls::name(detail::reciprocal_estimate(m, product), "recip_estimate");
  for (int i = 1; i <= 3; ++i) {
    cut();
    const auto f = hls::name(detail::newton_factor(m, r, product), "newton_", i, "_factor");
    cut();
    r = hls::name(detail::newton_refine(r, f, product), "newton_", i, "_recip");
  }
  cut();
  const auto s_product = hls::name(in.s * r, "s_product");
  const auto t_product = hls::name(in.t * r, "t_product");
  // Chosen here, from s and t, so that only UW bits of each cross the last stage.
  auto at_q_zero = [](const auto& x, const char* what) {
    const uv largest(hls::constant<(1ll << (F::uv_width - 1)) - 1>{});
    const uv smallest(hls::constant<-(1ll << (F::uv_width - 1))>{});
    return hls::name(hls::select(x < 0_c, smallest, hls::select(x == 0_c, uv(0_c), largest)), what, "_at_q_zero");
  };
  const uv u_at_q_zero = at_q_zero(in.s, "u");
  const uv v_at_q_zero = at_q_zero(in.t, "v");
  cut();
  auto quotient = [&](const auto& p, const uv& limit, const bit& repeat, const char* what) {
    const hls::scope named{what};
    // floor(p / 2^(sh - 1)), then (x + 1) / 2: floor(p / 2^sh + 1/2), rounded from the exact product.
    const auto aligned = hls::name(hls::wrap<hls::sint<F::aligned_width, D>>(p >> hls::constant<F::fixed_shift>{}) >> align, "aligned");
    const auto rounded = hls::name((aligned + 1_c) >> 1, "rounded");
    const auto in_range = hls::name(hls::select(repeat, hls::wrap<uv>(rounded), hls::saturate<uv>(rounded)), "in_range");
    return hls::name(hls::select(q_zero, limit, in_range), "quotient");
  };
  texel_coords<F::uv_width, D> out;
  out.u = quotient(s_product, u_at_q_zero, in.repeat_u, "u");
  out.v = quotient(t_product, v_at_q_zero, in.repeat_v, "v");
  cut();
  return out;
}

template <class F, class D>
texel_coords<F::uv_width, D> perspective_divide(const perspective_sample<F::s_width, F::q_frac, D>& in) {
  return perspective_divide<F>(in, [] {});
}

// The divider as a block: a sample in, its texel coordinates out `perspective_divider_stages`
// cycles later, one a cycle; a stall (texel_ready low) holds every stage.
template <int SW, int SF, int QF, int UW, int UF, class D>
struct perspective_divider : hls::block<D> {
  using format = perspective_format<SW, SF, QF, UW, UF>;

  hls::stream_in<perspective_sample<SW, QF, D>> in{this, "sample"};
  hls::stream_out<texel_coords<UW, D>> out{this, "texel"};
  hls::pipeline<D> pipe{this, "divide", perspective_divider_stages};

  std::string module_name() const override {
    return "perspective_divider_s" + std::to_string(SW) + "f" + std::to_string(SF) + "_q" + std::to_string(QF) + "_u" +
           std::to_string(UW) + "f" + std::to_string(UF);
  }
  std::string source_header() const override { return "raster/perspective_divider.hpp"; }
  std::string purpose() const override {
    const auto fixed = [](char sign, int width, int frac) {
      return sign + std::to_string(width - frac - (sign == 'S' ? 1 : 0)) + "." + std::to_string(frac);
    };
    return "perspective divide u = s/q, v = t/q (s, t " + fixed('S', SW, SF) + ", q " + fixed('U', QF + 1, QF) + ", u, v " +
           fixed('S', UW, UF) + " texels); out of range wraps where the axis repeats and saturates where it clamps, q = 0 gives the limit of s's sign (0 for s = 0)";
  }
  std::string timing() const override {
    return "latency " + std::to_string(perspective_divider_stages) +
           " cycles, one sample per cycle; stalls when texel_ready is low; error at most 0.5 + 2^" +
           std::to_string(format::error_exponent) + " ulp of u and v";
  }

 protected:
  void behaviour() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) { return perspective_divide<format>(in.data, [&] { p.stage(); }); });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
  }
};

// The geometric-visualisation preset's widths (512x384, textures up to 1024x1024 texels,
// q = near/w with 24 fraction bits): s and t S11.24, u and v S11.12 (two tiles of the
// largest texture either way). The sampler takes 8 fraction bits for its bilinear weights;
// the 4 more decide a nearest texel, which 8 bits rounded picked wrongly within 1/512 texel
// of a texel's edge (raster/colour_shade.hpp, texture_request).
using perspective_format_gv = perspective_format<36, 24, 24, 24, 12>;
template <class D>
using perspective_divider_gv = perspective_divider<36, 24, 24, 24, 12, D>;

}  // namespace tailor::raster
