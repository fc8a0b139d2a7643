// Reference rendering: barycentric interpolation in screen space, nearest texel, z-buffer on q.
#include "reference/reference.hpp"
#include "reference/pixel_box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tailor::reference {

host::grey_image render(const host::scene& s, const host::frame_geometry& g, int width, int height) {
  host::grey_image img{width, height, std::vector<std::uint16_t>(static_cast<std::size_t>(width) * height)};
  std::vector<double> radiance(img.pixels.size(), g.sky);
  std::vector<double> nearest(img.pixels.size(), 0.0);  // q: larger is nearer; 0 is the background
  std::vector<bool> covered(img.pixels.size(), false);
  for (const auto& t : g.triangles) {
    const auto& a = t.v[0];
    const auto& b = t.v[1];
    const auto& c = t.v[2];
    const double area = host::twice_area(a, b, c);
    if (!(area > 0)) continue;
    const auto [x_lo, x_hi, y_lo, y_hi] = pixels_under(a, b, c, width, height);
    for (int y = y_lo; y <= y_hi; ++y) {
      for (int x = x_lo; x <= x_hi; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        // Edge functions, positive inside for a counter-clockwise triangle with y down.
        auto edge = [&](const host::screen_vertex& p, const host::screen_vertex& q) {
          return -((q.x - p.x) * (py - p.y) - (q.y - p.y) * (px - p.x));
        };
        const double w0 = edge(b, c), w1 = edge(c, a), w2 = edge(a, b);
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double l0 = w0 / area, l1 = w1 / area, l2 = w2 / area;
        auto lerp = [&](double va, double vb, double vc) { return l0 * va + l1 * vb + l2 * vc; };
        const double q = lerp(a.q, b.q, c.q);
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        if (covered[i] && !(q > nearest[i])) continue;
        covered[i] = true;
        nearest[i] = q;
        double base = std::clamp(lerp(a.intensity, b.intensity, c.intensity), 0.0, 16383.0);
        if (t.texture >= 0) {
          const auto& tex = s.textures[static_cast<std::size_t>(t.texture)];
          const double u = lerp(a.u, b.u, c.u), v = lerp(a.v, b.v, c.v);
          const int tu = ((static_cast<int>(std::floor(u)) % tex.width) + tex.width) % tex.width;
          const int tv = ((static_cast<int>(std::floor(v)) % tex.height) + tex.height) % tex.height;
          base = base * (tex.texels[static_cast<std::size_t>(tv) * tex.width + tu] + 1) / 256.0;
        }
        const glm::dvec3 r = l0 * a.r + l1 * b.r + l2 * c.r;
        const double heat = t.heat * std::max(0.0, 1 - glm::dot(r, r));
        const double surface = std::min(16383.0, base + heat);
        const double tau = std::min(1.0, g.tau_far + g.tau_slope * q);
        radiance[i] = g.atmosphere + tau * (surface - g.atmosphere);
      }
    }
  }
  for (std::size_t i = 0; i < img.pixels.size(); ++i) {
    img.pixels[i] = static_cast<std::uint16_t>(std::clamp(std::nearbyint(radiance[i]), 0.0, 16383.0));
  }
  return img;
}

}  // namespace tailor::reference
