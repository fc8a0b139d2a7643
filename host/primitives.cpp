// Mesh generation for the built-in primitives and OBJ loading through tinyobjloader.
#include "host/primitives.hpp"

#include <tiny_obj_loader.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace tailor::host {

namespace {

constexpr double pi = 3.14159265358979323846;

glm::dvec3 place_point(const glm::dvec3& v, const placement& p) {
  const double a = p.rotate_degrees * pi / 180;
  const glm::dvec3 s = v * p.scale;
  return glm::dvec3(s.x * std::cos(a) + s.z * std::sin(a), s.y, -s.x * std::sin(a) + s.z * std::cos(a)) + p.at;
}

glm::dvec3 place_normal(const glm::dvec3& n, const placement& p) {
  const double a = p.rotate_degrees * pi / 180;
  return glm::normalize(glm::dvec3(n.x * std::cos(a) + n.z * std::sin(a), n.y, -n.x * std::sin(a) + n.z * std::cos(a)));
}

// Adds a flat quad a b c d (counter-clockwise seen from outside).
void add_quad(mesh& m, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d,
              const placement& p) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  const double t = p.texels_per_metre * p.scale;
  const double w = glm::length(b - a), h = glm::length(d - a);
  const glm::dvec2 uv[4] = {{0, 0}, {w * t, 0}, {w * t, h * t}, {0, h * t}};
  const glm::dvec3 corners[4] = {a, b, c, d};
  for (int i = 0; i < 4; ++i) m.vertices.push_back({place_point(corners[i], p), place_normal(n, p), uv[i]});
  for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

void add_triangle(mesh& m, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const placement& p) {
  const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
  const auto base = static_cast<std::uint32_t>(m.vertices.size());
  const double t = p.texels_per_metre * p.scale;
  m.vertices.push_back({place_point(a, p), place_normal(n, p), {0, 0}});
  m.vertices.push_back({place_point(b, p), place_normal(n, p), {glm::length(b - a) * t, 0}});
  m.vertices.push_back({place_point(c, p), place_normal(n, p), {0, glm::length(c - a) * t}});
  for (std::uint32_t i = 0; i < 3; ++i) m.indices.push_back(base + i);
}

// Smooth value noise on a lattice, deterministic in (seed, x, z).
double lattice(std::uint32_t seed, int x, int z) {
  std::uint32_t h = seed * 0x9e3779b9u ^ static_cast<std::uint32_t>(x) * 0x85ebca6bu ^ static_cast<std::uint32_t>(z) * 0xc2b2ae35u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return (h & 0xffffff) / double(0xffffff) * 2 - 1;
}

double smooth_noise(std::uint32_t seed, double x, double z) {
  const int x0 = static_cast<int>(std::floor(x)), z0 = static_cast<int>(std::floor(z));
  const double fx = x - x0, fz = z - z0;
  const double sx = fx * fx * (3 - 2 * fx), sz = fz * fz * (3 - 2 * fz);
  const double a = lattice(seed, x0, z0), b = lattice(seed, x0 + 1, z0);
  const double c = lattice(seed, x0, z0 + 1), d = lattice(seed, x0 + 1, z0 + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sz;
}

double terrain_local(double size, double height, std::uint32_t seed, double x, double z) {
  const double f = 4.0 / size;
  return height * (smooth_noise(seed, x * f, z * f) + 0.5 * smooth_noise(seed + 1, x * 2 * f, z * 2 * f));
}

}  // namespace

mesh make_box(const glm::dvec3& size, const placement& p) {
  mesh m;
  const glm::dvec3 h = size * 0.5;
  const glm::dvec3 v[8] = {{-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, h.y, -h.z}, {-h.x, h.y, -h.z},
                           {-h.x, -h.y, h.z},  {h.x, -h.y, h.z},  {h.x, h.y, h.z},  {-h.x, h.y, h.z}};
  add_quad(m, v[0], v[3], v[2], v[1], p);  // front (-z)
  add_quad(m, v[5], v[6], v[7], v[4], p);  // back (+z)
  add_quad(m, v[4], v[7], v[3], v[0], p);  // left (-x)
  add_quad(m, v[1], v[2], v[6], v[5], p);  // right (+x)
  add_quad(m, v[3], v[7], v[6], v[2], p);  // top
  add_quad(m, v[4], v[0], v[1], v[5], p);  // bottom
  return m;
}

mesh make_cylinder(double radius, double height, int segments, const placement& p) {
  mesh m;
  const double h = height / 2;
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * pi * i / segments, a1 = 2 * pi * (i + 1) / segments;
    const glm::dvec3 b0(radius * std::cos(a0), -h, radius * std::sin(a0)), b1(radius * std::cos(a1), -h, radius * std::sin(a1));
    const glm::dvec3 t0 = b0 + glm::dvec3(0, height, 0), t1 = b1 + glm::dvec3(0, height, 0);
    add_quad(m, b0, t0, t1, b1, p);
    add_triangle(m, glm::dvec3(0, h, 0), t1, t0, p);
  }
  return m;
}

mesh make_pyramid(const glm::dvec3& size, const placement& p) {
  mesh m;
  const glm::dvec3 h = size * 0.5;
  const glm::dvec3 apex(0, h.y, 0);
  const glm::dvec3 c[4] = {{-h.x, -h.y, -h.z}, {h.x, -h.y, -h.z}, {h.x, -h.y, h.z}, {-h.x, -h.y, h.z}};
  for (int i = 0; i < 4; ++i) add_triangle(m, c[i], apex, c[(i + 1) % 4], p);
  return m;
}

double terrain_height(double size, int, double height, std::uint32_t seed, const placement& p, double x, double z) {
  return terrain_local(size, height, seed, (x - p.at.x) / p.scale, (z - p.at.z) / p.scale) * p.scale + p.at.y;
}

mesh make_terrain(double size, int cells, double height, std::uint32_t seed, const placement& p) {
  mesh m;
  const double step = size / cells;
  const double t = p.texels_per_metre * p.scale;
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const double x = -size / 2 + i * step, z = -size / 2 + j * step;
      const double y = terrain_local(size, height, seed, x, z);
      const double e = 0.01 * step;
      const glm::dvec3 dx(2 * e, terrain_local(size, height, seed, x + e, z) - terrain_local(size, height, seed, x - e, z), 0);
      const glm::dvec3 dz(0, terrain_local(size, height, seed, x, z + e) - terrain_local(size, height, seed, x, z - e), 2 * e);
      m.vertices.push_back({place_point({x, y, z}, p), place_normal(glm::normalize(glm::cross(dz, dx)), p), {x * t, z * t}});
    }
  }
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (cells + 1) + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(cells + 1), d = c + 1;
      for (std::uint32_t k : {a, c, d, a, d, b}) m.indices.push_back(k);
    }
  }
  return m;
}

mesh load_obj(const std::string& path, const placement& p, const std::string& where) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config)) {
    throw scene_error(where + ": cannot read OBJ mesh " + path + (reader.Error().empty() ? "" : ": " + reader.Error()));
  }
  const auto& attrib = reader.GetAttrib();
  mesh m;
  for (const auto& shape : reader.GetShapes()) {
    for (std::size_t f = 0; f + 2 < shape.mesh.indices.size(); f += 3) {
      glm::dvec3 pos[3];
      for (int k = 0; k < 3; ++k) {
        const auto& idx = shape.mesh.indices[f + static_cast<std::size_t>(k)];
        pos[k] = {attrib.vertices[3 * idx.vertex_index], attrib.vertices[3 * idx.vertex_index + 1],
                  attrib.vertices[3 * idx.vertex_index + 2]};
      }
      const glm::dvec3 face_normal = glm::cross(pos[1] - pos[0], pos[2] - pos[0]);
      if (glm::length(face_normal) == 0) continue;  // degenerate in the file: skipped
      for (int k = 0; k < 3; ++k) {
        const auto& idx = shape.mesh.indices[f + static_cast<std::size_t>(k)];
        glm::dvec3 n = glm::normalize(face_normal);
        if (idx.normal_index >= 0) {
          n = glm::normalize(glm::dvec3(attrib.normals[3 * idx.normal_index], attrib.normals[3 * idx.normal_index + 1],
                                        attrib.normals[3 * idx.normal_index + 2]));
        }
        glm::dvec2 uv = {pos[k].x * p.texels_per_metre, pos[k].z * p.texels_per_metre};
        if (idx.texcoord_index >= 0) {
          uv = {attrib.texcoords[2 * idx.texcoord_index] * 64, attrib.texcoords[2 * idx.texcoord_index + 1] * 64};
        }
        m.vertices.push_back({place_point(pos[k], p), place_normal(n, p), uv});
        m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size() - 1));
      }
    }
  }
  if (m.indices.empty()) throw scene_error(where + ": OBJ mesh " + path + " has no triangles");
  return m;
}

}  // namespace tailor::host
