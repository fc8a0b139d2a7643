// A window triangle's attribute planes at its vertices' rounded positions, so that the
// quantised triangle spans the plane of the unrounded one (every configuration's host side).
#pragma once

#include <array>

#include "host/gv_geometry.hpp"

namespace tailor::host {

// A vertex's attributes where its rounding to the sub-pixel grid put it. Setup makes each
// attribute's plane from the vertices it is sent, so a vertex moved by the rounding with its
// attributes unchanged tilts the plane: by a gradient times up to half a sub-pixel at every
// pixel, which is a texel and more where a minified texture has tens of texels a pixel.
// Sent instead the exact plane's value at the rounded position, the three vertices span the
// exact plane again, as a GL rasteriser interpolates from the unrounded vertices. Where the
// rounding changes the triangle's area by more than a factor of two (slivers, sub-pixel
// triangles) the exact plane is no better a guess, and the vertices keep their values.
class snapped_planes {
 public:
  // `twice_area`: subpixel_twice_area() of the rounded vertices.
  snapped_planes(const window_triangle& t, const long long (&sx)[3], const long long (&sy)[3], long long twice_area, double subpixel)
      : t_(t),
        ex1_(t.v[1].x - t.v[0].x),
        ey1_(t.v[1].y - t.v[0].y),
        ex2_(t.v[2].x - t.v[0].x),
        ey2_(t.v[2].y - t.v[0].y),
        det_(ex1_ * ey2_ - ex2_ * ey1_) {
    // subpixel_twice_area() is positive counter-clockwise with y down, det_ the other way.
    if (det_ != 0) {
      const double ratio = -static_cast<double>(twice_area) / (subpixel * subpixel) / det_;
      exact_ = ratio >= 0.5 && ratio <= 2;
    }
    for (int k = 0; k < 3; ++k) {
      dx_[k] = static_cast<double>(sx[k]) / subpixel - t.v[0].x;
      dy_[k] = static_cast<double>(sy[k]) / subpixel - t.v[0].y;
    }
  }

  // The attribute `value_of(vertex)` at each vertex's rounded position.
  template <class F>
  std::array<double, 3> at(F value_of) const {
    const std::array<double, 3> a{value_of(t_.v[0]), value_of(t_.v[1]), value_of(t_.v[2])};
    if (!exact_) return a;
    const double a1 = a[1] - a[0], a2 = a[2] - a[0];
    // The gradients of the plane through the exact vertices (Cramer's rule).
    const double gx = (a1 * ey2_ - a2 * ey1_) / det_, gy = (ex1_ * a2 - ex2_ * a1) / det_;
    std::array<double, 3> out;
    for (int k = 0; k < 3; ++k) out[static_cast<std::size_t>(k)] = a[0] + gx * dx_[k] + gy * dy_[k];
    return out;
  }

 private:
  const window_triangle& t_;
  double ex1_, ey1_, ex2_, ey2_, det_;
  double dx_[3] = {}, dy_[3] = {};
  bool exact_ = false;
};

}  // namespace tailor::host
