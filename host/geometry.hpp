// Host geometry: transform, light, clip and project a scene's triangles for one frame, in
// floating point, to screen-space triangles ready for setup (docs/ir-model.md).
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "host/scene.hpp"
#include "raster/config.hpp"

namespace tailor::host {

// A vertex in screen space: pixel coordinates (y down, pixel centres at +0.5), q = near/w
// (1 at the near plane, linear in screen space), and the attributes that are interpolated
// linearly in screen space.
struct screen_vertex {
  double x = 0, y = 0;
  double q = 0;
  double intensity = 0;  // base radiance, sensor counts
  double u = 0, v = 0;   // texel coordinates
  glm::dvec3 r{0};       // offset from the triangle's heat source in units of its radius
};

struct screen_triangle {
  screen_vertex v[3];  // counter-clockwise on screen (positive area with y down)
  int texture = -1;    // scene texture index, -1 for none
  double heat = 0;     // heat amplitude (counts) where r = 0; 0 without a heat source
};

struct geometry_stats {
  long long input = 0;        // triangles in the scene
  long long back_facing = 0;  // culled: facing away from the camera
  long long off_screen = 0;   // culled: outside the view or behind the camera
  long long near_clipped = 0; // clipped by the near plane (and kept)
  long long guard_clipped = 0;// clipped to the guard band (and kept)
  long long degenerate = 0;   // culled: no area, or no pixel centre after quantisation
  long long over_limit = 0;   // dropped: beyond the per-frame triangle limit
  long long output = 0;       // triangles sent to setup
  geometry_stats& operator+=(const geometry_stats& o);
};

struct geometry_options {
  int width = 128, height = 128;
  double guard = 128;     // screen coordinates are kept within [-guard, size + guard)
  int max_triangles = raster::ir_config::max_triangles;  // beyond: dropped, counted as over_limit
};

struct frame_geometry {
  std::vector<screen_triangle> triangles;
  geometry_stats stats;
  double tau_far = 0.4;      // depth cue: transmittance = min(1, tau_far + tau_slope * q)
  double tau_slope = 0;
  double atmosphere = 0;     // counts that depth cueing blends towards
  double sky = 0;            // counts of pixels that no triangle covers
};

frame_geometry project_frame(const scene& s, int frame, const geometry_options& options = {});

// Screen-space twice-area (positive for counter-clockwise with y down).
double twice_area(const screen_vertex& a, const screen_vertex& b, const screen_vertex& c);

}  // namespace tailor::host
