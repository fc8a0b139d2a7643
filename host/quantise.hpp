// Rounding a host value to a fixed-point field: to nearest, clamped to the field's range.
#pragma once

#include <algorithm>
#include <cmath>

namespace tailor::host {

// std::nearbyint(v) in the default rounding mode (to nearest, ties to even), inline: the
// library's is a call, and the host quantises some 18 values a triangle. Below 2^52, adding
// 2^52 to |v| leaves no fraction bits, so the addition rounds |v| to an integer (ties to
// even) and the subtraction is exact; the sign goes back on after (-0.4 gives -0, as
// nearbyint's). From 2^52 on a double is an integer already (NaN and the infinities are
// returned as they are). tests/host/gv_scene_test.cpp checks it against std::nearbyint.
inline double round_to_nearest(double v) {
  constexpr double two52 = 0x1p52;
  const double magnitude = std::fabs(v);
  if (!(magnitude < two52)) return v;
  return std::copysign((magnitude + two52) - two52, v);
}

inline long long round_clamp(double v, long long lo, long long hi) {
  const double r = round_to_nearest(v);
  if (!(r > static_cast<double>(lo))) return lo;  // NaN too
  if (r > static_cast<double>(hi)) return hi;
  return static_cast<long long>(r);
}

// The exponent of the power of two at or above v (texture sides are powers of two).
inline int log2_of(int v) {
  int l = 0;
  while ((1 << l) < v) ++l;
  return l;
}

// A vertex coordinate in pixels to the configuration's signed sub-pixel field.
template <class C>
long long subpixels(double pixels) {
  constexpr long long coord_max = (1LL << (C::coord_bits - 1)) - 1;
  return round_clamp(pixels * (1 << C::subpixel_bits), -coord_max - 1, coord_max);
}

// Twice a triangle's area on the sub-pixel grid (counter-clockwise with y down is positive):
// a quantised triangle with none is dropped as degenerate.
inline long long subpixel_twice_area(const long long (&sx)[3], const long long (&sy)[3]) {
  return -((sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]));
}

// Whether a triangle's closed bounding box on the sub-pixel grid holds a pixel centre of
// the frame (pixel x's centre is at x + 1/2). A triangle that holds none covers no pixel,
// whatever the edge rules, and the host need not send it.
template <class C>
bool bounds_hold_a_pixel_centre(const long long (&sx)[3], const long long (&sy)[3]) {
  constexpr long long one = 1LL << C::subpixel_bits, half = one / 2;
  auto axis = [&](const long long (&v)[3], int pixels) {
    const long long lo = std::min({v[0], v[1], v[2]}), hi = std::max({v[0], v[1], v[2]});
    // The first centre at or after lo: ceil((lo - half) / one), within the frame.
    const long long first = std::max<long long>(0, lo - half >= 0 ? (lo - half + one - 1) / one : -((half - lo) / one));
    return first < pixels && first * one + half <= hi;
  };
  return axis(sx, C::width) && axis(sy, C::height);
}

}  // namespace tailor::host
