// Reciprocals without a divider, shared by the polygon setup and the perspective divider:
// leading-bit normalisation to a 29-bit mantissa, a linear estimate, Newton-Raphson steps.
//
// Each product goes through `mul(a, b)`, so that the serial setup can run them through its
// one shared multiplier (raster/setup.hpp); the other callers pass a plain product.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::raster::detail {

inline constexpr int mantissa_frac = 28;  // a normalised mantissa m is m / 2^28, in [1, 2)

// Leading-bit normalisation of a W-bit value: m holds its top 29 bits with bit 28 set, and
// v = (m / 2^28) * 2^(28 - z); z is negative when v has more than 29 bits. v = 0 gives m = 0.
// `what` names the values (area_leading_0_to_3 ...).
template <int W, class D>
void normalise29(const hls::uint<W, D>& v, hls::uint<29, D>& m, hls::sint<8, D>& z, const std::string& what) {
  static_assert(W >= 29 && W <= 64);
  const hls::scope named{what};
  hls::name(v, "magnitude");
  hls::uint<7, D> leading = hls::uint<7, D>(0);
  // Unrolled, so that in the value domain each bit's test and leading's value are constants
  // (the C-sim runs this per textured pixel); tracing records the same nodes either way.
#pragma GCC unroll 64
  for (int i = 0; i < W; ++i) {
    // The highest set bit wins (later iterations override).
    hls::when(v[i], [&] { leading = hls::uint<7, D>(W - 1 - i); });
    // Named every four bits, where the priority chain would break into wires anyway.
    if (i % 4 == 3 || i == W - 1) hls::name(leading, "leading_0_to_", i);
  }
  z = hls::wrap<hls::sint<8>>(leading - hls::constant<W - 29>{});
  m = hls::bits<W - 1, W - 29>(v << leading);
}

// The estimate r of 1/m for a mantissa m in [1, 2) (28 fraction bits), 30 fraction bits:
// 1/m ~ 24/17 - 8/17 m, within 1/17.
template <class D, class Mul>
hls::sint<32, D> reciprocal_estimate(const hls::uint<29, D>& m, Mul&& mul) {
  const hls::uint<30> eight_seventeenths(505290270);
  const hls::uint<31> twentyfour_seventeenths(1515870810);
  const auto term = mul(m, eight_seventeenths) >> 28;
  return hls::wrap<hls::sint<32, D>>(twentyfour_seventeenths - term);
}

// A Newton-Raphson iteration r <- r (2 - m r) is two products: the factor f = 2 - m r (30
// fraction bits), then r f. Each truncates; from the estimate, three iterations leave r
// within 2^-28 of 1/m relative (-2^-30.0 to 2^-28.9 over the 2^25 mantissas of
// tests/raster/perspective_test.cpp, every one that a 25-bit value normalises to among them).
template <class D, class Mul>
hls::sint<32, D> newton_factor(const hls::uint<29, D>& m, const hls::sint<32, D>& r, Mul&& mul) {
  const auto e = mul(m, r) >> 28;
  return hls::wrap<hls::sint<32, D>>(hls::uint<32>(0x80000000u) - e);
}
template <class D, class Mul>
hls::sint<32, D> newton_refine(const hls::sint<32, D>& r, const hls::sint<32, D>& f, Mul&& mul) {
  return hls::wrap<hls::sint<32, D>>(mul(r, f) >> 30);
}

}  // namespace tailor::raster::detail
