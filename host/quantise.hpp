// Rounding a host value to a fixed-point field: to nearest, clamped to the field's range.
#pragma once

#include <cmath>

namespace tailor::host {

inline long long round_clamp(double v, long long lo, long long hi) {
  const double r = std::nearbyint(v);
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

}  // namespace tailor::host
