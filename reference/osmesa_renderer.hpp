// Mesa's llvmpipe on one thread (OSMesa, off screen) drawing a gv frame's window triangles,
// the host's lit, clipped and projected ones that the C-sim draws: the software GL that the
// C-sim's speed is measured against (docs/gv-model.md, "Against llvmpipe").
#pragma once

#include <memory>
#include <string>

#include "host/gv_geometry.hpp"
#include "host/image.hpp"
#include "host/scene.hpp"

namespace tailor::reference {

// How perspective-correct texture reaches GL from the window triangles.
enum class gl_perspective {
  // Each vertex is sent back in clip space with w = 1/q (glVertex4f(x w, y w, z w, w)), so
  // that GL interpolates every attribute perspective-correctly itself, as an application's
  // GL draws; Gouraud colour is then perspective-corrected too, unlike the model's.
  by_w,
  // w = 1 and the texture coordinates (u q, v q, 0, q) (glTexCoord4f): every attribute is
  // affine on screen and GL divides by q per fragment (projective texture), as the model and
  // the C-sim do; colour matches the model exactly.
  projective_texcoords,
};

// An OSMesa RGBA context with a 16-bit depth buffer (as the gv configuration's), llvmpipe
// forced to one rasteriser thread, the scene's textures uploaded once as RGBA8 objects with
// each material's wrap and filter, GL_MODULATE, depth test GL_LESS, smooth shading.
class osmesa_renderer {
 public:
  // Takes what it needs of the scene (background, textures) now. Sets LP_NUM_THREADS=1
  // before the context is made. Mesa reads it, and GALLIUM_DRIVER, when it makes its screen,
  // at the first context of the process: a context made before with other values keeps them
  // for all. Throws std::runtime_error when OSMesa makes no context or renders with anything
  // but llvmpipe.
  explicit osmesa_renderer(const host::scene& s, int width = 512, int height = 384,
                           gl_perspective perspective = gl_perspective::by_w);
  ~osmesa_renderer();
  osmesa_renderer(const osmesa_renderer&) = delete;
  osmesa_renderer& operator=(const osmesa_renderer&) = delete;

  // Clears to the scene's background and draws the triangles in order; returns after
  // glFinish(), when the frame is in the buffer. Throws std::runtime_error on a GL error.
  void draw(const host::window_frame& frame);

  // The last frame drawn, top row first (converted from GL's bottom-up RGBA buffer).
  host::rgb_image image() const;

  // glGetString(GL_RENDERER) and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const;
  const std::string& version() const;

 private:
  struct state;
  std::unique_ptr<state> state_;
};

}  // namespace tailor::reference
