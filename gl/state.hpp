// The GL 1.1 state of one context: what the API calls set and the vertex pipeline reads.
#pragma once

#include <GL/gl.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "host/lighting.hpp"

namespace tailor::gl {

struct context;

// A matrix stack: GL's depth limits (32 modelview, 2 projection and texture, the least the
// specification allows).
struct matrix_stack {
  std::vector<glm::dmat4> m{glm::dmat4(1)};
  std::size_t limit = 32;
  glm::dmat4& top() { return m.back(); }
  const glm::dmat4& top() const { return m.back(); }
};

// A GL light as set (position and spot direction already in eye space).
struct light_state {
  glm::dvec4 ambient{0, 0, 0, 1}, diffuse{0, 0, 0, 1}, specular{0, 0, 0, 1};
  glm::dvec4 position{0, 0, 1, 0};
  glm::dvec3 spot_direction{0, 0, -1};
  double spot_exponent = 0, spot_cutoff = 180;
  double constant = 1, linear = 0, quadratic = 0;
};

struct material_state {
  glm::dvec4 ambient{0.2, 0.2, 0.2, 1}, diffuse{0.8, 0.8, 0.8, 1}, specular{0, 0, 0, 1}, emission{0, 0, 0, 1};
  double shininess = 0;
};

// A texture object: RGBA texels as given (1D textures are one row), and its parameters.
struct texture_object {
  GLenum target = 0;  // GL_TEXTURE_1D or GL_TEXTURE_2D once bound
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  GLenum min_filter = GL_NEAREST_MIPMAP_LINEAR, mag_filter = GL_LINEAR;
  GLenum wrap_s = GL_REPEAT, wrap_t = GL_REPEAT;
  std::uint64_t generation = 0;  // bumped by every change of the texels: the driver's cache key
  std::vector<bool> levels;      // the mipmap levels given (only level 0 is drawn)
  bool mipmap_complete = false;  // every level down to 1x1 given
  bool complete() const { return width > 0 && height > 0 && !rgba.empty(); }
};

// One vertex array's pointer.
struct array_pointer {
  bool enabled = false;
  GLint size = 4;
  GLenum type = GL_FLOAT;
  GLsizei stride = 0;
  const void* pointer = nullptr;
};

// A vertex as it leaves the per-vertex stage: positions in eye and clip space, its lit
// colours (front and back), and its texture coordinates after the texture matrix.
struct pipeline_vertex {
  glm::dvec4 eye{0, 0, 0, 1};
  glm::dvec4 clip{0, 0, 0, 1};
  glm::dvec4 front{1}, back{1};
  glm::dvec4 tex{0, 0, 0, 1};
};

inline pipeline_vertex lerp_vertex(const pipeline_vertex& a, const pipeline_vertex& b, double t) {
  return {a.eye + (b.eye - a.eye) * t, a.clip + (b.clip - a.clip) * t, a.front + (b.front - a.front) * t,
          a.back + (b.back - a.back) * t, a.tex + (b.tex - a.tex) * t};
}

using list_command = std::function<void(context&)>;

struct capability_flags {
  bool depth_test = false, cull_face = false, lighting = false, normalize = false, rescale_normal = false;
  bool texture_1d = false, texture_2d = false, scissor_test = false, colour_material = false;
  bool blend = false, alpha_test = false, fog = false, polygon_offset_fill = false, dither = true;
  bool line_smooth = false, point_smooth = false, polygon_smooth = false, stencil_test = false;
  std::array<bool, host::max_lights> light{};
  std::array<bool, 6> clip_plane{};
};

struct vertex_arrays {
  array_pointer vertex, normal, colour, texcoord;
};

struct gl_state {
  capability_flags enabled;
  GLenum error = GL_NO_ERROR;

  // Framebuffer.
  std::array<GLint, 4> viewport{0, 0, 0, 0};
  std::array<GLint, 4> scissor{0, 0, 0, 0};
  glm::dvec4 clear_colour{0, 0, 0, 0};
  double clear_depth = 1;
  std::array<bool, 4> colour_mask{true, true, true, true};
  bool depth_mask = true;
  GLenum depth_func = GL_LESS;
  double depth_near = 0, depth_far = 1;
  GLint pack_alignment = 4, unpack_alignment = 4, unpack_row_length = 0, pack_row_length = 0;

  // Transform.
  GLenum matrix_mode = GL_MODELVIEW;
  matrix_stack modelview, projection{{glm::dmat4(1)}, 2}, texture{{glm::dmat4(1)}, 2};
  std::array<glm::dvec4, 6> clip_planes{};  // eye space

  // Current vertex attributes.
  glm::dvec4 colour{1, 1, 1, 1};
  glm::dvec3 normal{0, 0, 1};
  glm::dvec4 texcoord{0, 0, 0, 1};

  // Lighting and shading.
  std::array<light_state, host::max_lights> lights = [] {
    std::array<light_state, host::max_lights> l{};
    l[0].diffuse = l[0].specular = glm::dvec4(1);  // GL_LIGHT0's defaults differ from the others'
    return l;
  }();
  std::array<material_state, 2> material{};  // front, back
  glm::dvec4 light_model_ambient{0.2, 0.2, 0.2, 1};
  bool local_viewer = false, two_sided = false;
  GLenum colour_material_face = GL_FRONT_AND_BACK, colour_material_mode = GL_AMBIENT_AND_DIFFUSE;
  GLenum shade_model = GL_SMOOTH;
  GLenum front_face = GL_CCW, cull_face = GL_BACK;
  GLenum polygon_mode_front = GL_FILL, polygon_mode_back = GL_FILL;
  double line_width = 1, point_size = 1;
  double polygon_offset_factor = 0, polygon_offset_units = 0;

  // Textures.
  GLuint bound_1d = 0, bound_2d = 0;
  GLenum tex_env_mode = GL_MODULATE;
  glm::dvec4 tex_env_colour{0};

  // Fog, blending, alpha (accepted as state; drawn where the configuration can).
  GLenum fog_mode = GL_EXP;
  double fog_density = 1, fog_start = 0, fog_end = 1;
  glm::dvec4 fog_colour{0};
  GLenum blend_src = GL_ONE, blend_dst = GL_ZERO;
  GLenum alpha_func = GL_ALWAYS;
  double alpha_ref = 0;

  vertex_arrays arrays;
  GLenum render_mode = GL_RENDER;
};

}  // namespace tailor::gl
