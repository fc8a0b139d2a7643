// An independent floating-point renderer of the geometric-visualisation model
// (docs/gv-model.md): GL 1.1 vertex lighting, clipping in homogeneous coordinates, Gouraud
// RGB, perspective-correct texture with nearest or bilinear sampling, MODULATE, a depth
// buffer (GL_LESS), pixel-centre coverage. Double precision throughout; it shares no code with
// the bit-accurate pipeline, and its frames are the baseline that PSNR is measured against.
#pragma once

#include <glm/glm.hpp>

#include <span>

#include "host/image.hpp"
#include "host/gv_geometry.hpp"
#include "host/scene.hpp"

namespace tailor::reference {

// A lit triangle as the rasteriser takes it (clip space, lit colour, texel coordinates).
using gv_vertex = host::lit_vertex;
using gv_triangle = host::lit_triangle;

struct gv_stats {
  long long input = 0;       // triangles in
  long long back_facing = 0; // culled after clipping (GL_CULL_FACE, GL_BACK)
  long long clipped = 0;     // crossed the near or far plane (and were clipped)
  long long invisible = 0;   // wholly outside the near or far plane, or no area
  long long drawn = 0;       // rasterised (a clipped triangle counts once)
  long long fragments = 0;   // pixel centres covered
  long long written = 0;     // fragments that passed the depth test
  long long covered = 0;     // pixels written at least once (the rest show the background)
};

struct gv_frame {
  host::rgb_image image;
  gv_stats stats;
};

// A texel sample at texel coordinates (u, v) (texel (i, j) covers [i, i+1) x [j, j+1); row 0 is
// the image's top row), RGB in 0..1.
glm::dvec3 sample(const host::texture& t, host::texture_wrap wrap, host::texture_filter filter, glm::dvec2 uv);

// Clears to `background` and draws the triangles in order.
gv_frame rasterise(std::span<const gv_triangle> triangles, const glm::dvec3& background, int width, int height);

// Transforms and lights a gv scene's meshes for a frame (camera from its path) and
// rasterises them.
gv_frame render_gv(const host::scene& s, int frame, int width = 512, int height = 384);

}  // namespace tailor::reference
