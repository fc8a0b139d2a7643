// Built-in mesh primitives (box, cylinder, pyramid, terrain) and OBJ meshes, in world space.
#pragma once

#include <glm/glm.hpp>

#include <string>

#include "host/scene.hpp"

namespace tailor::host {

// Where a primitive goes: scaled, turned about the vertical axis, then moved.
struct placement {
  glm::dvec3 at{0};
  double rotate_degrees = 0;
  double scale = 1;
  double texels_per_metre = 8;  // texture coordinates of generated primitives
};

mesh make_box(const glm::dvec3& size, const placement& p);
mesh make_cylinder(double radius, double height, int segments, const placement& p);
mesh make_pyramid(const glm::dvec3& size, const placement& p);
// A square heightfield of cells x cells quads, heights from smooth seeded noise.
mesh make_terrain(double size, int cells, double height, std::uint32_t seed, const placement& p);
// Height of that terrain at (x, z), for placing objects on it.
double terrain_height(double size, int cells, double height, std::uint32_t seed, const placement& p, double x, double z);
// Throws scene_error naming `where` if the file cannot be read, and the OBJ file's line for a
// face index out of range or a number that is not finite. Faces with no area are skipped and
// counted in mesh::degenerate_faces.
mesh load_obj(const std::string& path, const placement& p, const std::string& where);

}  // namespace tailor::host
