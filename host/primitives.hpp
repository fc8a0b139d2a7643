// Built-in mesh primitives (box, cylinder, pyramid, terrain, heightfield, torus) and OBJ meshes,
// in world space.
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
// The plotted functions of a heightfield, on the square [-1, 1]^2 (docs/scene.md).
enum class plot_function { sinc, peaks };
double plot_value(plot_function f, double x, double z);
// Colour maps of a heightfield's vertices by height; none leaves the material's colours.
enum class colour_map { none, jet, viridis };
glm::dvec3 colour_of(colour_map map, double t);  // t in [0, 1]

// A plot of y = height * f(2x / size, 2z / size) over a square of side `size`, cells x cells
// quads (two triangles each). Texture coordinates run from 0 to uv_span (in texels) across it,
// along x and z; with a colour map the vertices carry the map's colour of their height (lowest
// vertex 0, highest 1) and the mesh has vertex_colours.
mesh make_heightfield(double size, int cells, double height, plot_function f, colour_map map,
                      const glm::dvec2& uv_span, const placement& p);
// A torus about the vertical axis (tilted about x by tilt_degrees before the placement's
// rotation): `radius` from its centre to the tube's centre, `tube` the tube's radius, segments
// around the axis and sides around the tube (two triangles each); texture coordinates run
// from 0 to uv_span.x around the axis and 0 to uv_span.y around the tube.
mesh make_torus(double radius, double tube, int segments, int sides, double tilt_degrees, const glm::dvec2& uv_span,
                const placement& p);
// Throws scene_error naming `where` if the file cannot be read, and the OBJ file's line for a
// face index out of range or a number that is not finite. Faces with no area are skipped and
// counted in mesh::degenerate_faces.
mesh load_obj(const std::string& path, const placement& p, const std::string& where);

}  // namespace tailor::host
