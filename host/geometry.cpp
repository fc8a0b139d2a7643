// Geometry stage in double precision: per-vertex radiance, culling, clipping, projection.
#include "host/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace tailor::host {

geometry_stats& geometry_stats::operator+=(const geometry_stats& o) {
  input += o.input;
  back_facing += o.back_facing;
  off_screen += o.off_screen;
  near_clipped += o.near_clipped;
  guard_clipped += o.guard_clipped;
  degenerate += o.degenerate;
  over_limit += o.over_limit;
  output += o.output;
  return *this;
}

double twice_area(const screen_vertex& a, const screen_vertex& b, const screen_vertex& c) {
  // y points down, so a counter-clockwise triangle on screen has a negative cross product.
  return -((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

namespace {

// A vertex during clipping: clip-space position plus the attributes (linear in screen
// space, so they are interpolated with perspective weights while clipping in 3D).
struct clip_vertex {
  glm::dvec4 clip{0};
  double intensity = 0, u = 0, v = 0;
  glm::dvec3 r{0};
};

clip_vertex lerp(const clip_vertex& a, const clip_vertex& b, double t) {
  clip_vertex o;
  o.clip = a.clip + (b.clip - a.clip) * t;
  o.intensity = a.intensity + (b.intensity - a.intensity) * t;
  o.u = a.u + (b.u - a.u) * t;
  o.v = a.v + (b.v - a.v) * t;
  o.r = a.r + (b.r - a.r) * t;
  return o;
}

screen_vertex lerp(const screen_vertex& a, const screen_vertex& b, double t) {
  screen_vertex o;
  o.x = a.x + (b.x - a.x) * t;
  o.y = a.y + (b.y - a.y) * t;
  o.q = a.q + (b.q - a.q) * t;
  o.intensity = a.intensity + (b.intensity - a.intensity) * t;
  o.u = a.u + (b.u - a.u) * t;
  o.v = a.v + (b.v - a.v) * t;
  o.r = a.r + (b.r - a.r) * t;
  return o;
}

// Sutherland-Hodgman against one plane: keeps the side where f(v) >= 0.
template <class V, class F>
std::vector<V> clip_polygon(const std::vector<V>& in, F&& f) {
  std::vector<V> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const V& a = in[i];
    const V& b = in[(i + 1) % in.size()];
    const double fa = f(a), fb = f(b);
    if (fa >= 0) out.push_back(a);
    if ((fa >= 0) != (fb >= 0)) out.push_back(lerp(a, b, fa / (fa - fb)));
  }
  return out;
}

double vertex_radiance(const scene& s, const material& m, const glm::dvec3& normal) {
  const auto& r = s.radiance;
  const double black_body = r.zero_counts + r.counts_per_kelvin * (m.temperature - r.ambient_temperature);
  const double sun = r.sun_counts * std::max(0.0, glm::dot(glm::normalize(normal), r.sun_direction));
  return std::clamp(m.emissivity * black_body + sun, 0.0, 16383.0);
}

}  // namespace

frame_geometry project_frame(const scene& s, int frame, const geometry_options& options) {
  frame_geometry out;
  const auto cam = s.camera_at(frame);
  const glm::dmat4 view = glm::lookAt(cam.position, cam.target, glm::dvec3(0, 1, 0));
  const double aspect = static_cast<double>(options.width) / options.height;
  const glm::dmat4 projection = glm::perspective(glm::radians(s.fov_degrees), aspect, s.near_plane, s.far_plane);
  const glm::dmat4 to_clip = projection * view;
  const double w_px = options.width, h_px = options.height, g = options.guard;
  const auto& rad = s.radiance;
  out.tau_far = rad.cue_far_transmittance;
  out.tau_slope = (1 - rad.cue_far_transmittance) * rad.cue_distance / s.near_plane;
  out.atmosphere = rad.atmosphere_counts;
  out.sky = rad.sky_counts;

  for (const auto& m : s.meshes) {
    const material& mat = s.materials[static_cast<std::size_t>(m.material)];
    for (std::size_t t = 0; t < m.triangles(); ++t) {
      ++out.stats.input;
      const vertex* wv[3];
      for (int k = 0; k < 3; ++k) wv[k] = &m.vertices[m.indices[3 * t + static_cast<std::size_t>(k)]];
      const glm::dvec3 face = glm::cross(wv[1]->position - wv[0]->position, wv[2]->position - wv[0]->position);
      if (glm::dot(face, cam.position - wv[0]->position) <= 0) {
        ++out.stats.back_facing;
        continue;
      }
      // The heat source that contributes most to this triangle (checked at its corners and centre).
      int best = -1;
      double best_heat = 0;
      const glm::dvec3 centre = (wv[0]->position + wv[1]->position + wv[2]->position) / 3.0;
      for (std::size_t h = 0; h < s.heat.size(); ++h) {
        const auto& src = s.heat[h];
        double strongest = 0;
        for (const glm::dvec3& p : {wv[0]->position, wv[1]->position, wv[2]->position, centre}) {
          const glm::dvec3 d = (p - src.position) / src.radius;
          strongest = std::max(strongest, src.power * (1 - glm::dot(d, d)));
        }
        // A triangle larger than the source may hold it inside: test the closest point of the plane.
        const glm::dvec3 n = glm::normalize(face);
        const glm::dvec3 foot = src.position - n * glm::dot(src.position - wv[0]->position, n);
        const glm::dvec3 df = (foot - src.position) / src.radius;
        strongest = std::max(strongest, src.power * (1 - glm::dot(df, df)));
        if (strongest > best_heat) {
          best_heat = strongest;
          best = static_cast<int>(h);
        }
      }
      std::vector<clip_vertex> poly(3);
      for (int k = 0; k < 3; ++k) {
        clip_vertex& c = poly[static_cast<std::size_t>(k)];
        c.clip = to_clip * glm::dvec4(wv[k]->position, 1.0);
        c.intensity = vertex_radiance(s, mat, wv[k]->normal);
        c.u = wv[k]->uv.x;
        c.v = wv[k]->uv.y;
        if (best >= 0) c.r = (wv[k]->position - s.heat[static_cast<std::size_t>(best)].position) / s.heat[static_cast<std::size_t>(best)].radius;
      }
      // Entirely outside one side of the view volume: culled.
      auto all_outside = [&](auto f) { return std::all_of(poly.begin(), poly.end(), f); };
      if (all_outside([](const clip_vertex& c) { return c.clip.x > c.clip.w; }) ||
          all_outside([](const clip_vertex& c) { return c.clip.x < -c.clip.w; }) ||
          all_outside([](const clip_vertex& c) { return c.clip.y > c.clip.w; }) ||
          all_outside([](const clip_vertex& c) { return c.clip.y < -c.clip.w; }) ||
          all_outside([](const clip_vertex& c) { return c.clip.z > c.clip.w; }) ||
          all_outside([&](const clip_vertex& c) { return c.clip.w < s.near_plane; })) {
        ++out.stats.off_screen;
        continue;
      }
      // Near plane (w >= near): the only clip that must happen in 3D.
      if (std::any_of(poly.begin(), poly.end(), [&](const clip_vertex& c) { return c.clip.w < s.near_plane; })) {
        poly = clip_polygon(poly, [&](const clip_vertex& c) { return c.clip.w - s.near_plane; });
        ++out.stats.near_clipped;
      }
      std::vector<screen_vertex> screen;
      for (const auto& c : poly) {
        screen_vertex v;
        v.x = (c.clip.x / c.clip.w + 1) * 0.5 * w_px;
        v.y = (1 - c.clip.y / c.clip.w) * 0.5 * h_px;
        v.q = s.near_plane / c.clip.w;
        v.intensity = c.intensity;
        v.u = c.u;
        v.v = c.v;
        v.r = c.r;
        screen.push_back(v);
      }
      // Guard band: the fixed-point coordinates hold [-guard, size + guard).
      const bool outside_guard = std::any_of(screen.begin(), screen.end(), [&](const screen_vertex& v) {
        return v.x < -g || v.x > w_px + g - 1 || v.y < -g || v.y > h_px + g - 1;
      });
      if (outside_guard) {
        screen = clip_polygon(screen, [&](const screen_vertex& v) { return v.x + g; });
        screen = clip_polygon(screen, [&](const screen_vertex& v) { return w_px + g - 1 - v.x; });
        screen = clip_polygon(screen, [&](const screen_vertex& v) { return v.y + g; });
        screen = clip_polygon(screen, [&](const screen_vertex& v) { return h_px + g - 1 - v.y; });
        ++out.stats.guard_clipped;
        if (screen.size() < 3) {
          ++out.stats.off_screen;
          continue;
        }
      }
      // Fan-triangulate; orient each counter-clockwise on screen.
      for (std::size_t k = 1; k + 1 < screen.size(); ++k) {
        screen_triangle tri;
        tri.v[0] = screen[0];
        tri.v[1] = screen[k];
        tri.v[2] = screen[k + 1];
        const double area = twice_area(tri.v[0], tri.v[1], tri.v[2]);
        if (!(std::fabs(area) > 1e-9)) {
          ++out.stats.degenerate;
          continue;
        }
        if (area < 0) std::swap(tri.v[1], tri.v[2]);
        tri.texture = mat.texture;
        tri.heat = best >= 0 ? std::clamp(mat.emissivity * s.heat[static_cast<std::size_t>(best)].power, 0.0, 16383.0) : 0;
        if (static_cast<int>(out.triangles.size()) >= options.max_triangles) {
          ++out.stats.over_limit;
          continue;
        }
        out.triangles.push_back(tri);
      }
    }
  }
  out.stats.output = static_cast<long long>(out.triangles.size());
  return out;
}

}  // namespace tailor::host
