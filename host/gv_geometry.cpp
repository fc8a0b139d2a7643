// Host geometry of the geometric visualisation: transform and light, then clip, project, cull.
#include "host/gv_geometry.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <stdexcept>

#include "host/lighting.hpp"

namespace tailor::host {

std::vector<lit_triangle> light_gv_frame(const scene& s, int frame, int width, int height) {
  if (s.pipeline != pipeline_kind::gv) throw std::invalid_argument("light_gv_frame: " + s.file + " is not a gv scene");
  const auto cam = s.camera_at(frame);
  const glm::dmat4 view = glm::lookAt(cam.position, cam.target, glm::dvec3(0, 1, 0));
  const glm::dmat4 projection = glm::perspective(glm::radians(s.fov_degrees), static_cast<double>(width) / height,
                                                 s.near_plane, s.far_plane);
  // GL transforms a light's position by the modelview when it is given: here, the view (the
  // lights are fixed in the world). Normals take the inverse transpose.
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(view)));
  std::vector<light_source> lights;
  for (const auto& l : s.lights) {
    light_source e = l.light;
    e.direction = glm::dmat3(view) * l.light.direction;
    lights.push_back(e);
  }
  std::vector<lit_triangle> triangles;
  triangles.reserve(s.triangles());
  for (const auto& m : s.meshes) {
    const auto& mat = s.materials[static_cast<std::size_t>(m.material)];
    std::vector<lit_vertex> lit(m.vertices.size());
    for (std::size_t k = 0; k < m.vertices.size(); ++k) {
      const auto& v = m.vertices[k];
      light_material colour = mat.colour;
      if (m.vertex_colours) colour.ambient = colour.diffuse = v.colour;  // GL_COLOR_MATERIAL
      lit[k] = {projection * view * glm::dvec4(v.position, 1),
                light_vertex(colour, s.lighting, lights, normal_matrix * v.normal), v.uv};
    }
    const texture* tex = mat.texture >= 0 ? &s.textures[static_cast<std::size_t>(mat.texture)] : nullptr;
    for (std::size_t t = 0; t < m.triangles(); ++t) {
      lit_triangle tri;
      for (int k = 0; k < 3; ++k) tri.v[k] = lit[m.indices[3 * t + static_cast<std::size_t>(k)]];
      tri.texture = tex;
      tri.wrap = mat.wrap;
      tri.filter = mat.filter;
      triangles.push_back(tri);
    }
  }
  return triangles;
}


window_frame project_lit(const scene& s, const std::vector<lit_triangle>& lit, int width, int height, double guard) {
  window_frame out;
  // Clip planes: near and far (-w <= z <= w), and the guard band: window x in
  // [-guard, width + guard) is |x_ndc| <= 1 + 2 guard / width.
  const double gx = 1 + 2 * guard / width, gy = 1 + 2 * guard / height;
  const auto planes = std::array<std::function<double(const lit_vertex&)>, 6>{
      [](const lit_vertex& v) { return v.clip.z + v.clip.w; },
      [](const lit_vertex& v) { return v.clip.w - v.clip.z; },
      [gx](const lit_vertex& v) { return gx * v.clip.w - v.clip.x; },
      [gx](const lit_vertex& v) { return gx * v.clip.w + v.clip.x; },
      [gy](const lit_vertex& v) { return gy * v.clip.w - v.clip.y; },
      [gy](const lit_vertex& v) { return gy * v.clip.w + v.clip.y; }};
  for (const auto& t : lit) {
    ++out.stats.input;
    std::vector<lit_vertex> poly(t.v, t.v + 3);
    bool outside = false, crossed = false;
    for (const auto& plane : planes) {
      const auto in = std::count_if(poly.begin(), poly.end(), [&](const lit_vertex& v) { return plane(v) >= 0; });
      if (in == 0) outside = true;
      if (in != static_cast<long>(poly.size())) crossed = true;
    }
    if (outside) {
      ++out.stats.invisible;
      continue;
    }
    if (crossed) {
      for (const auto& plane : planes) poly = clip_polygon(poly, plane);
      ++out.stats.clipped;
    }
    // After the near plane, w >= near > 0: the division is safe.
    std::vector<window_vertex> win;
    for (const auto& v : poly) {
      const double inv_w = 1 / v.clip.w;
      win.push_back({(v.clip.x * inv_w + 1) * 0.5 * width, (1 - v.clip.y * inv_w) * 0.5 * height, s.near_plane * inv_w,
                     v.colour, v.uv * (s.near_plane * inv_w)});
    }
    if (win.size() < 3) {
      ++out.stats.invisible;
      continue;
    }
    // Twice the area with y down: positive when counter-clockwise on screen.
    auto twice_area = [](const window_vertex& a, const window_vertex& b, const window_vertex& c) {
      return -((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    };
    double total = 0;
    for (std::size_t k = 1; k + 1 < win.size(); ++k) total += twice_area(win[0], win[k], win[k + 1]);
    if (!(total > 0)) {
      ++(total < 0 ? out.stats.back_facing : out.stats.invisible);
      continue;
    }
    const int tex = t.texture ? static_cast<int>(t.texture - s.textures.data()) : -1;
    for (std::size_t k = 1; k + 1 < win.size(); ++k) {
      if (!(twice_area(win[0], win[k], win[k + 1]) > 0)) continue;
      out.triangles.push_back({{win[0], win[k], win[k + 1]}, tex, t.wrap, t.filter, t.wrap});
      ++out.stats.output;
    }
  }
  return out;
}

}  // namespace tailor::host
