// The pixels whose centres a screen-space triangle may cover: its bounding box, clipped to
// the frame. Both reference renderers visit these and test each centre exactly.
#pragma once

#include <algorithm>
#include <cmath>

namespace tailor::reference {

struct pixel_box {
  int x_lo, x_hi, y_lo, y_hi;  // inclusive; empty when lo > hi
};

template <class Vertex>
pixel_box pixels_under(const Vertex& a, const Vertex& b, const Vertex& c, int width, int height) {
  return {std::max(0, static_cast<int>(std::floor(std::min({a.x, b.x, c.x})))),
          std::min(width - 1, static_cast<int>(std::ceil(std::max({a.x, b.x, c.x})))),
          std::max(0, static_cast<int>(std::floor(std::min({a.y, b.y, c.y})))),
          std::min(height - 1, static_cast<int>(std::ceil(std::max({a.y, b.y, c.y}))))};
}

}  // namespace tailor::reference
