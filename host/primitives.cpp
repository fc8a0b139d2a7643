// Mesh generation for the built-in primitives and OBJ loading through tinyobjloader.
#include "host/primitives.hpp"

#include <tiny_obj_loader.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <sstream>
#include <string_view>
#include <vector>

namespace tailor::host {

namespace {

// Two triangles a cell of a (cells + 1)^2 grid of vertices, row by row, counter-clockwise
// seen from above.
void append_grid_triangles(mesh& m, int cells) {
  for (int j = 0; j < cells; ++j) {
    for (int i = 0; i < cells; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (cells + 1) + i);
      const auto b = a + 1, c = a + static_cast<std::uint32_t>(cells + 1), d = c + 1;
      for (std::uint32_t k : {a, c, d, a, d, b}) m.indices.push_back(k);
    }
  }
}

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
double lattice(std::uint32_t seed, std::int64_t x, std::int64_t z) {
  std::uint32_t h = seed * 0x9e3779b9u ^ static_cast<std::uint32_t>(x) * 0x85ebca6bu ^ static_cast<std::uint32_t>(z) * 0xc2b2ae35u;
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  h *= 0x846ca68bu;
  h ^= h >> 16;
  return (h & 0xffffff) / double(0xffffff) * 2 - 1;
}

double smooth_noise(std::uint32_t seed, double x, double z) {
  // 64-bit lattice coordinates: a point far out on a small terrain (a placement up to 1e6
  // over a terrain of scale 1e-6) is beyond int. From 2^52 on a double has no fraction, so
  // the clamp changes nothing there but keeps the conversion defined.
  constexpr double limit = 4503599627370496.0;
  x = std::clamp(x, -limit, limit);
  z = std::clamp(z, -limit, limit);
  const auto x0 = static_cast<std::int64_t>(std::floor(x)), z0 = static_cast<std::int64_t>(std::floor(z));
  const double fx = x - static_cast<double>(x0), fz = z - static_cast<double>(z0);
  const double sx = fx * fx * (3 - 2 * fx), sz = fz * fz * (3 - 2 * fz);
  const double a = lattice(seed, x0, z0), b = lattice(seed, x0 + 1, z0);
  const double c = lattice(seed, x0, z0 + 1), d = lattice(seed, x0 + 1, z0 + 1);
  return (a + (b - a) * sx) + ((c + (d - c) * sx) - (a + (b - a) * sx)) * sz;
}

double terrain_local(double size, double height, std::uint32_t seed, double x, double z) {
  const double f = 4.0 / size;
  return height * (smooth_noise(seed, x * f, z * f) + 0.5 * smooth_noise(seed + 1, x * 2 * f, z * 2 * f));
}

// What load_obj needs to know of an OBJ file before tinyobjloader reads it: the lines of its
// v, vn and vt statements, and faces checked index by index. The lines are split and the
// face corners parsed as tinyobjloader does (its `safeGetline` and `parseTriple`), so the
// two agree on every index.
struct obj_scan {
  std::vector<std::size_t> vertex_lines, normal_lines, texcoord_lines;  // line of the k-th v, vn, vt
  long long short_faces = 0;        // faces of fewer than three corners (tinyobjloader drops them)
  long long polygon_triangles = 0;  // n - 2 for each face of n >= 3 corners
};

bool obj_space(char c) { return c == ' ' || c == '\t'; }
bool obj_line_end(char c) { return c == '\r' || c == '\n' || c == '\0'; }

// One index as atoi reads it (leading white space, a sign, digits; nothing is 0), with the
// text it came from; `fits` is false beyond int, where atoi's result is meaningless.
struct obj_number {
  long long value = 0;
  std::string_view text;
  bool fits = true;
};

obj_number obj_atoi(const char* s) {
  while (*s == ' ' || (*s >= '\t' && *s <= '\r')) ++s;
  const char* begin = s;
  bool negative = false;
  if (*s == '+' || *s == '-') negative = *s++ == '-';
  obj_number n;
  for (; *s >= '0' && *s <= '9'; ++s) {
    if (n.value <= (1LL << 40)) n.value = n.value * 10 + (*s - '0');
    else n.fits = false;
  }
  if (negative) n.value = -n.value;
  if (n.value > std::numeric_limits<int>::max() || n.value < std::numeric_limits<int>::min()) n.fits = false;
  n.text = std::string_view(begin, static_cast<std::size_t>(s - begin));
  return n;
}

// Calls f(line number, line) for each line as tinyobjloader splits them (at \n, \r\n or \r;
// a line ends at its first NUL, as tinyobjloader reads it through c_str()).
template <class F>
void obj_lines(const std::string& text, F&& f) {
  std::size_t number = 0, i = 0;
  while (i < text.size()) {
    const std::size_t end = text.find_first_of("\r\n", i);
    const std::size_t stop = end == std::string::npos ? text.size() : end;
    std::string line = text.substr(i, stop - i);
    f(++number, line.c_str());
    i = stop == text.size() ? stop : stop + 1;
    if (stop < text.size() && text[stop] == '\r' && i < text.size() && text[i] == '\n') ++i;
  }
}

obj_scan scan_obj(const std::string& text, const std::string& path, const std::string& where) {
  obj_scan scan;
  auto statement = [](const char* t) {
    t += std::strspn(t, " \t");
    if (t[0] == 'v' && obj_space(t[1])) return 'v';
    if (t[0] == 'v' && t[1] == 'n' && obj_space(t[2])) return 'n';
    if (t[0] == 'v' && t[1] == 't' && obj_space(t[2])) return 't';
    if (t[0] == 'f' && obj_space(t[1])) return 'f';
    return ' ';
  };
  obj_lines(text, [&](std::size_t line, const char* t) {
    const char kind = statement(t);
    if (kind == 'v') scan.vertex_lines.push_back(line);
    else if (kind == 'n') scan.normal_lines.push_back(line);
    else if (kind == 't') scan.texcoord_lines.push_back(line);
  });
  // Positive indices count from the start of the file (tinyobjloader accepts any vertex of
  // the file); negative ones back from the statements before the face.
  std::size_t vertices = 0, normals = 0, texcoords = 0;
  obj_lines(text, [&](std::size_t line, const char* t) {
    const char kind = statement(t);
    if (kind == 'v') ++vertices;
    else if (kind == 'n') ++normals;
    else if (kind == 't') ++texcoords;
    if (kind != 'f') return;
    auto index = [&](const char* what, const char* plural, std::size_t before, std::size_t in_file) {
      const obj_number n = obj_atoi(t);
      auto bad = [&](const std::string& why) {
        throw scene_error(fmt::format("{}: {}:{}: {} index {} {}", where, path, line, what,
                                      n.text.empty() ? "(none)" : std::string(n.text), why));
      };
      if (n.text.empty() || n.value == 0) bad("is not allowed: OBJ indices start at 1 (or count back from -1)");
      if (n.value > 0 && (!n.fits || static_cast<std::size_t>(n.value) > in_file)) {
        bad(fmt::format("is out of range: the file has {} {}", in_file, plural));
      }
      if (n.value < 0 && (!n.fits || static_cast<std::size_t>(-n.value) > before)) {
        bad(fmt::format("is out of range: {} {} come before this line", before, plural));
      }
      t += std::strcspn(t, "/ \t\r");
    };
    t += std::strspn(t, " \t");
    t += 2;
    t += std::strspn(t, " \t");
    long long corners = 0;
    while (!obj_line_end(t[0])) {
      index("vertex", "vertices", vertices, scan.vertex_lines.size());
      if (t[0] == '/') {
        ++t;
        if (t[0] == '/') {
          ++t;
          index("normal", "normals", normals, scan.normal_lines.size());
        } else {
          index("texture coordinate", "texture coordinates", texcoords, scan.texcoord_lines.size());
          if (t[0] == '/') {
            ++t;
            index("normal", "normals", normals, scan.normal_lines.size());
          }
        }
      }
      ++corners;
      t += std::strspn(t, " \t\r");
    }
    if (corners < 3) ++scan.short_faces;
    else scan.polygon_triangles += corners - 2;
  });
  return scan;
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
  append_grid_triangles(m, cells);
  return m;
}

double plot_value(plot_function f, double x, double z) {
  if (f == plot_function::sinc) {
    // Four rings out to the square's edge.
    const double rho = 4 * pi * std::sqrt(x * x + z * z);
    return rho < 1e-9 ? 1.0 : std::sin(rho) / rho;
  }
  // MATLAB's peaks(3x, 3z), scaled to about -0.8..1.
  const double u = 3 * x, v = 3 * z;
  return (3 * (1 - u) * (1 - u) * std::exp(-u * u - (v + 1) * (v + 1)) -
          10 * (u / 5 - u * u * u - std::pow(v, 5)) * std::exp(-u * u - v * v) -
          std::exp(-(u + 1) * (u + 1) - v * v) / 3) / 8;
}

glm::dvec3 colour_of(colour_map map, double t) {
  t = std::clamp(t, 0.0, 1.0);
  if (map == colour_map::jet) {
    return glm::clamp(glm::dvec3(1.5 - std::fabs(4 * t - 3), 1.5 - std::fabs(4 * t - 2), 1.5 - std::fabs(4 * t - 1)),
                      glm::dvec3(0), glm::dvec3(1));
  }
  if (map == colour_map::viridis) {
    // matplotlib's viridis at t = 0, 0.1, ..., 1, interpolated linearly between.
    static constexpr std::uint32_t table[11] = {0x440154, 0x482475, 0x414487, 0x355f8d, 0x2a788e, 0x21918c,
                                                0x22a884, 0x44bf70, 0x7ad151, 0xbddf26, 0xfde725};
    auto rgb = [](std::uint32_t c) { return glm::dvec3((c >> 16) & 0xff, (c >> 8) & 0xff, c & 0xff) / 255.0; };
    const double x = t * 10;
    const int i = std::min(9, static_cast<int>(x));
    return glm::mix(rgb(table[i]), rgb(table[i + 1]), x - i);
  }
  return glm::dvec3(1);
}

mesh make_heightfield(double size, int cells, double height, plot_function f, colour_map map,
                      const glm::dvec2& uv_span, const placement& p) {
  mesh m;
  const double step = size / cells;
  auto y_of = [&](double x, double z) { return height * plot_value(f, 2 * x / size, 2 * z / size); };
  for (int j = 0; j <= cells; ++j) {
    for (int i = 0; i <= cells; ++i) {
      const double x = -size / 2 + i * step, z = -size / 2 + j * step;
      const double e = 0.01 * step;
      const glm::dvec3 dx(2 * e, y_of(x + e, z) - y_of(x - e, z), 0);
      const glm::dvec3 dz(0, y_of(x, z + e) - y_of(x, z - e), 2 * e);
      const glm::dvec2 uv(uv_span.x * i / cells, uv_span.y * j / cells);
      m.vertices.push_back({place_point({x, y_of(x, z), z}, p), place_normal(glm::normalize(glm::cross(dz, dx)), p), uv});
    }
  }
  if (map != colour_map::none) {
    // By height before placement, so that the map spans the plotted range whatever the scale.
    std::vector<double> heights;
    for (int j = 0; j <= cells; ++j)
      for (int i = 0; i <= cells; ++i) heights.push_back(plot_value(f, 2.0 * i / cells - 1, 2.0 * j / cells - 1));
    const double lo = *std::min_element(heights.begin(), heights.end());
    const double hi = *std::max_element(heights.begin(), heights.end());
    for (std::size_t k = 0; k < heights.size(); ++k) {
      m.vertices[k].colour = colour_of(map, hi > lo ? (heights[k] - lo) / (hi - lo) : 0.5);
    }
    m.vertex_colours = true;
  }
  append_grid_triangles(m, cells);
  return m;
}

mesh make_torus(double radius, double tube, int segments, int sides, double tilt_degrees, const glm::dvec2& uv_span,
                const placement& p) {
  mesh m;
  const double tilt = tilt_degrees * pi / 180;
  auto tilted = [&](const glm::dvec3& v) {
    return glm::dvec3(v.x, v.y * std::cos(tilt) - v.z * std::sin(tilt), v.y * std::sin(tilt) + v.z * std::cos(tilt));
  };
  for (int i = 0; i <= segments; ++i) {
    const double theta = 2 * pi * i / segments;
    for (int j = 0; j <= sides; ++j) {
      const double phi = 2 * pi * j / sides;
      const glm::dvec3 n(std::cos(phi) * std::cos(theta), std::sin(phi), std::cos(phi) * std::sin(theta));
      const glm::dvec3 centre(radius * std::cos(theta), 0, radius * std::sin(theta));
      const glm::dvec2 uv(uv_span.x * i / segments, uv_span.y * j / sides);
      m.vertices.push_back({place_point(tilted(centre + tube * n), p), place_normal(tilted(n), p), uv});
    }
  }
  // Around the tube before around the axis: counter-clockwise seen from outside.
  for (int i = 0; i < segments; ++i) {
    for (int j = 0; j < sides; ++j) {
      const auto a = static_cast<std::uint32_t>(i * (sides + 1) + j);
      const auto up = a + 1, next = a + static_cast<std::uint32_t>(sides + 1), both = next + 1;
      for (std::uint32_t k : {a, up, both, a, both, next}) m.indices.push_back(k);
    }
  }
  return m;
}

mesh load_obj(const std::string& path, const placement& p, const std::string& where) {
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw scene_error(where + ": cannot read OBJ mesh " + path);
    std::stringstream ss;
    ss << in.rdbuf();
    text = ss.str();
  }
  // tinyobjloader keeps out-of-range face indices as they are (and reads vertices through
  // them when it splits polygons), and names no line: every index is checked here first.
  const obj_scan scan = scan_obj(text, path, where);
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  tinyobj::ObjReader reader;
  // From a string with no material text: the scene gives the material, so an `mtllib` line
  // opens no other file.
  if (!reader.ParseFromString(text, "", config)) {
    throw scene_error(where + ": cannot read OBJ mesh " + path + (reader.Error().empty() ? "" : ": " + reader.Error()));
  }
  const auto& attrib = reader.GetAttrib();
  const auto vertex_count = attrib.vertices.size() / 3, normal_count = attrib.normals.size() / 3,
             texcoord_count = attrib.texcoords.size() / 2;
  if (vertex_count != scan.vertex_lines.size() || normal_count != scan.normal_lines.size() ||
      texcoord_count != scan.texcoord_lines.size()) {
    throw scene_error(fmt::format("{}: OBJ mesh {}: tinyobjloader read {} v, {} vn, {} vt lines where there are {}, {}, {}",
                                  where, path, vertex_count, normal_count, texcoord_count, scan.vertex_lines.size(),
                                  scan.normal_lines.size(), scan.texcoord_lines.size()));
  }
  auto finite = [&](const std::vector<tinyobj::real_t>& values, std::size_t k, std::size_t n,
                    const std::vector<std::size_t>& lines, const char* what) {
    for (std::size_t c = 0; c < n; ++c) {
      if (!std::isfinite(values[n * k + c])) {
        throw scene_error(fmt::format("{}: {}:{}: {} {} is not a finite number", where, path, lines[k], what, values[n * k + c]));
      }
    }
  };
  for (std::size_t k = 0; k < vertex_count; ++k) finite(attrib.vertices, k, 3, scan.vertex_lines, "vertex coordinate");
  for (std::size_t k = 0; k < normal_count; ++k) finite(attrib.normals, k, 3, scan.normal_lines, "normal component");
  for (std::size_t k = 0; k < texcoord_count; ++k) finite(attrib.texcoords, k, 2, scan.texcoord_lines, "texture coordinate");
  // The scan has already rejected every index outside these counts; this keeps the reads
  // below safe whatever tinyobjloader made of the lines.
  auto checked = [&](int index, std::size_t count) {
    if (index < 0 || static_cast<std::size_t>(index) >= count) {
      throw scene_error(fmt::format("{}: OBJ mesh {}: tinyobjloader gave index {} of {}", where, path, index, count));
    }
    return static_cast<std::size_t>(index);
  };
  mesh m;
  long long triangles_in_file = 0;
  for (const auto& shape : reader.GetShapes()) {
    triangles_in_file += static_cast<long long>(shape.mesh.indices.size() / 3);
    for (std::size_t f = 0; f + 2 < shape.mesh.indices.size(); f += 3) {
      glm::dvec3 pos[3];
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = checked(shape.mesh.indices[f + static_cast<std::size_t>(k)].vertex_index, vertex_count);
        pos[k] = {attrib.vertices[3 * i], attrib.vertices[3 * i + 1], attrib.vertices[3 * i + 2]};
      }
      const glm::dvec3 face_normal = glm::cross(pos[1] - pos[0], pos[2] - pos[0]);
      if (!(glm::length(face_normal) > 0)) {
        ++m.degenerate_faces;  // no area: skipped, counted
        continue;
      }
      for (int k = 0; k < 3; ++k) {
        const auto& idx = shape.mesh.indices[f + static_cast<std::size_t>(k)];
        glm::dvec3 n = glm::normalize(face_normal);
        if (idx.normal_index != -1) {
          const std::size_t i = checked(idx.normal_index, normal_count);
          const glm::dvec3 file_normal(attrib.normals[3 * i], attrib.normals[3 * i + 1], attrib.normals[3 * i + 2]);
          // A zero normal has no direction: the face's own is the best guess.
          if (glm::length(file_normal) > 0) n = glm::normalize(file_normal);
        }
        glm::dvec2 uv = {pos[k].x * p.texels_per_metre, pos[k].z * p.texels_per_metre};
        if (idx.texcoord_index != -1) {
          const std::size_t i = checked(idx.texcoord_index, texcoord_count);
          uv = {attrib.texcoords[2 * i] * 64, attrib.texcoords[2 * i + 1] * 64};
        }
        m.vertices.push_back({place_point(pos[k], p), place_normal(n, p), uv});
        m.indices.push_back(static_cast<std::uint32_t>(m.vertices.size() - 1));
      }
    }
  }
  // Faces of fewer than three corners, and polygons the triangulation left short of n - 2
  // triangles, are dropped inside tinyobjloader: counted here from the scan.
  m.degenerate_faces += scan.short_faces + std::max(0LL, scan.polygon_triangles - triangles_in_file);
  if (m.indices.empty()) throw scene_error(where + ": OBJ mesh " + path + " has no triangles");
  return m;
}

}  // namespace tailor::host
