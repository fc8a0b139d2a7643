// Host geometry of the geometric visualisation: a gv scene's vertices transformed and lit
// (GL 1.1 vertex lighting), and for the pipeline clipped, projected and culled to window
// triangles ready for quantisation (docs/gv-model.md).
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "host/scene.hpp"

namespace tailor::host {

// A vertex after transform and lighting: clip-space position, lit colour (0..1), texel
// coordinates.
struct lit_vertex {
  glm::dvec4 clip{0, 0, 0, 1};
  glm::dvec3 colour{0};
  glm::dvec2 uv{0};
};

struct lit_triangle {
  lit_vertex v[3];                         // counter-clockwise (seen from the front) in clip space
  const host::texture* texture = nullptr;  // RGBA texels; none: the lit colour alone
  texture_wrap wrap = texture_wrap::repeat;
  texture_filter filter = texture_filter::bilinear;
};

// The vertex a fraction t of the way from a to b (the clipper's cut).
inline lit_vertex lerp_vertex(const lit_vertex& a, const lit_vertex& b, double t) {
  return {a.clip + (b.clip - a.clip) * t, a.colour + (b.colour - a.colour) * t, a.uv + (b.uv - a.uv) * t};
}

// Sutherland-Hodgman against one plane: keeps the part where plane(v) >= 0. The cut is
// lerp_vertex(a, b, t) for the vertex type (found by argument-dependent lookup); in clip space
// that is the perspective-correct value at the cut.
template <class Vertex, class Plane>
std::vector<Vertex> clip_polygon(const std::vector<Vertex>& in, Plane&& plane) {
  std::vector<Vertex> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Vertex& a = in[i];
    const Vertex& b = in[(i + 1) % in.size()];
    const double fa = plane(a), fb = plane(b);
    if (fa >= 0) out.push_back(a);
    if ((fa >= 0) != (fb >= 0)) out.push_back(lerp_vertex(a, b, fa / (fa - fb)));
  }
  return out;
}

// Every triangle of a gv scene's meshes at a frame (camera from its path), lit.
std::vector<lit_triangle> light_gv_frame(const scene& s, int frame, int width, int height);

// A vertex in the window: pixels (y down, centres at +1/2), q = near/w (1 at the near plane,
// linear in screen space), colour linear in screen space (Gouraud), and u q, v q (linear in
// screen space: perspective-correct texture divides them by q per pixel).
struct window_vertex {
  double x = 0, y = 0;
  double q = 0;
  glm::dvec3 colour{0};
  glm::dvec2 uv_q{0};
};

inline window_vertex lerp_vertex(const window_vertex& a, const window_vertex& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.q + (b.q - a.q) * t, a.colour + (b.colour - a.colour) * t,
          a.uv_q + (b.uv_q - a.uv_q) * t};
}

struct window_triangle {
  window_vertex v[3];  // counter-clockwise on screen (positive area with y down)
  int texture = -1;    // scene texture index, -1 for none
  texture_wrap wrap = texture_wrap::repeat;  // along u
  texture_filter filter = texture_filter::bilinear;
  texture_wrap wrap_v = texture_wrap::repeat;
};

struct window_stats {
  long long input = 0;        // lit triangles
  long long invisible = 0;    // wholly outside a clip plane, or no area
  long long clipped = 0;      // crossed the near, far or guard planes (and were clipped)
  long long back_facing = 0;  // culled
  long long output = 0;       // window triangles (a clipped polygon gives several)
};

struct window_frame {
  std::vector<window_triangle> triangles;
  window_stats stats;
};

// Clips the lit triangles to the near and far planes and to a guard band of `guard` pixels
// beyond each side of the window, divides by w and culls back faces.
window_frame project_lit(const scene& s, const std::vector<lit_triangle>& lit, int width, int height, double guard);

}  // namespace tailor::host
