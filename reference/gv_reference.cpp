// The gv reference: double-precision transform, lighting, clipping and per-pixel-centre
// rasterisation with perspective-correct texture and a depth buffer.
#include "reference/gv_reference.hpp"
#include "reference/pixel_box.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>
#include <vector>

#include "host/lighting.hpp"

namespace tailor::reference {

namespace {

// A vertex in window coordinates: x right, y down, pixel centres at +0.5; z in [0, 1] (GL's
// default depth range); q = 1/w for perspective correction.
struct window_vertex {
  double x, y, z, q;
  glm::dvec3 colour;
  glm::dvec2 uv_q;  // uv / w
};

// Twice the signed area, positive for counter-clockwise in GL's window coordinates (y up),
// which is clockwise here with y down.
double area(const window_vertex& a, const window_vertex& b, const window_vertex& c) {
  return -((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

// (A scene's textures repeat or clamp to the edge; GL_CLAMP's border, which only GL programs
// ask for, is read here as the edge.)
int wrap_index(int i, int n, host::texture_wrap wrap) {
  if (wrap != host::texture_wrap::repeat) return std::clamp(i, 0, n - 1);
  return ((i % n) + n) % n;
}

// Texel indices far outside the texture (clamped coordinates, or huge repeats) stay in int.
int floor_index(double x) { return static_cast<int>(std::floor(std::clamp(x, -1e9, 1e9))); }

glm::dvec3 texel(const host::texture& t, int i, int j) {
  const std::size_t k = 4 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(t.width) + static_cast<std::size_t>(i));
  return glm::dvec3(t.rgba[k], t.rgba[k + 1], t.rgba[k + 2]) / 255.0;
}

}  // namespace

glm::dvec3 sample(const host::texture& t, host::texture_wrap wrap, host::texture_filter filter, glm::dvec2 uv) {
  if (t.rgba.size() != 4 * static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height) || t.width < 1 ||
      t.height < 1) {
    throw std::invalid_argument("sample: texture '" + t.name + "' has no RGBA texels (an ir texture?)");
  }
  if (filter == host::texture_filter::nearest) {
    return texel(t, wrap_index(floor_index(uv.x), t.width, wrap), wrap_index(floor_index(uv.y), t.height, wrap));
  }
  // GL_LINEAR: the four texels whose centres surround the point.
  const double x = uv.x - 0.5, y = uv.y - 0.5;
  const int i0 = floor_index(x), j0 = floor_index(y);
  const double a = x - std::floor(x), b = y - std::floor(y);
  const int i = wrap_index(i0, t.width, wrap), i1 = wrap_index(i0 + 1, t.width, wrap);
  const int j = wrap_index(j0, t.height, wrap), j1 = wrap_index(j0 + 1, t.height, wrap);
  return (1 - a) * (1 - b) * texel(t, i, j) + a * (1 - b) * texel(t, i1, j) + (1 - a) * b * texel(t, i, j1) +
         a * b * texel(t, i1, j1);
}

gv_frame rasterise(std::span<const gv_triangle> triangles, const glm::dvec3& background, int width, int height) {
  gv_frame f;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<glm::dvec3> colour(n, glm::clamp(background, glm::dvec3(0), glm::dvec3(1)));
  std::vector<double> depth(n, 1.0);  // glClearDepth(1)
  for (const auto& t : triangles) {
    ++f.stats.input;
    std::vector<gv_vertex> poly(t.v, t.v + 3);
    auto outside = [&](auto g) { return std::all_of(poly.begin(), poly.end(), [&](const gv_vertex& v) { return g(v) < 0; }); };
    auto near_plane = [](const gv_vertex& v) { return v.clip.z + v.clip.w; };  // z >= -w
    auto far_plane = [](const gv_vertex& v) { return v.clip.w - v.clip.z; };   // z <= w
    if (outside(near_plane) || outside(far_plane)) {
      ++f.stats.invisible;
      continue;
    }
    if (std::any_of(poly.begin(), poly.end(), [&](const gv_vertex& v) { return near_plane(v) < 0 || far_plane(v) < 0; })) {
      poly = host::clip_polygon(host::clip_polygon(poly, near_plane), far_plane);
      ++f.stats.clipped;
    }
    // Clipped to the near plane, w >= near > 0 wherever z >= -w (a GL projection): the
    // division is safe. A vertex with w <= 0 left here is degenerate.
    std::vector<window_vertex> win;
    for (const auto& v : poly) {
      if (!(v.clip.w > 0)) break;
      const double q = 1 / v.clip.w;
      win.push_back({(v.clip.x * q + 1) * 0.5 * width, (1 - v.clip.y * q) * 0.5 * height, (v.clip.z * q + 1) * 0.5, q,
                     v.colour, v.uv * q});
    }
    if (win.size() != poly.size() || win.size() < 3) {
      ++f.stats.invisible;
      continue;
    }
    double total = 0;
    for (std::size_t k = 1; k + 1 < win.size(); ++k) total += area(win[0], win[k], win[k + 1]);
    if (!(total > 0)) {
      ++(total < 0 ? f.stats.back_facing : f.stats.invisible);
      continue;
    }
    ++f.stats.drawn;
    for (std::size_t k = 1; k + 1 < win.size(); ++k) {
      const window_vertex& a = win[0];
      const window_vertex& b = win[k];
      const window_vertex& c = win[k + 1];
      const double ar = area(a, b, c);
      if (!(ar > 0)) continue;
      const auto [x_lo, x_hi, y_lo, y_hi] = pixels_under(a, b, c, width, height);
      for (int y = y_lo; y <= y_hi; ++y) {
        for (int x = x_lo; x <= x_hi; ++x) {
          const double px = x + 0.5, py = y + 0.5;
          // Edge functions, as reference.cpp: a centre on an edge belongs to the triangle. Each
          // edge is evaluated from its lower end point, so that the two triangles sharing it
          // get exactly opposite values and no centre falls between them in rounding.
          auto edge = [&](const window_vertex& p, const window_vertex& q) {
            const bool swap = q.y < p.y || (q.y == p.y && q.x < p.x);
            const window_vertex& s = swap ? q : p;
            const window_vertex& e = swap ? p : q;
            const double v = -((e.x - s.x) * (py - s.y) - (e.y - s.y) * (px - s.x));
            return swap ? -v : v;
          };
          const double w0 = edge(b, c), w1 = edge(c, a), w2 = edge(a, b);
          if (w0 < 0 || w1 < 0 || w2 < 0) continue;
          ++f.stats.fragments;
          const double l0 = w0 / ar, l1 = w1 / ar, l2 = w2 / ar;
          // Window z is affine in screen space; so is Gouraud colour (as in the hardware).
          const double z = l0 * a.z + l1 * b.z + l2 * c.z;
          const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
          if (!(z < depth[i])) continue;  // GL_LESS
          ++f.stats.written;
          depth[i] = z;
          glm::dvec3 c_out = l0 * a.colour + l1 * b.colour + l2 * c.colour;
          if (t.texture) {
            const double q = l0 * a.q + l1 * b.q + l2 * c.q;
            const glm::dvec2 uv = (l0 * a.uv_q + l1 * b.uv_q + l2 * c.uv_q) / q;
            c_out *= sample(*t.texture, t.wrap, t.filter, uv);  // GL_MODULATE
          }
          colour[i] = c_out;
        }
      }
    }
  }
  f.image = {width, height, std::vector<std::uint8_t>(3 * n)};
  f.stats.covered = std::count_if(depth.begin(), depth.end(), [](double z) { return z < 1; });
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      f.image.pixels[3 * i + static_cast<std::size_t>(k)] =
          static_cast<std::uint8_t>(std::nearbyint(std::clamp(colour[i][k], 0.0, 1.0) * 255));
    }
  }
  return f;
}

gv_frame render_gv(const host::scene& s, int frame, int width, int height) {
  return rasterise(host::light_gv_frame(s, frame, width, height), s.background, width, height);
}

}  // namespace tailor::reference
