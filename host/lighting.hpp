// OpenGL 1.1 fixed-function vertex lighting (docs/gv-model.md): per-vertex RGB from up to eight
// directional lights, a material and the global ambient, evaluated in eye space.
#pragma once

#include <glm/glm.hpp>

#include <span>

namespace tailor::host {

// GL_MAX_LIGHTS: the least the GL 1.1 specification allows, and what an OpenGL front end offers.
constexpr int max_lights = 8;

// A directional light (GL: a position with w = 0). Its direction is in eye space and points
// towards the light; it need not be unit length. GL's defaults for GL_LIGHT0.
struct light_source {
  glm::dvec3 direction{0, 0, 1};
  glm::dvec3 ambient{0};
  glm::dvec3 diffuse{1};
  glm::dvec3 specular{1};
};

// GL's material state, front face; GL's defaults.
struct light_material {
  glm::dvec3 ambient{0.2};
  glm::dvec3 diffuse{0.8};
  glm::dvec3 specular{0};
  glm::dvec3 emission{0};
  double shininess = 0;  // 0..128
};

// GL_LIGHT_MODEL_AMBIENT, with an infinite viewer and one-sided lighting (GL's defaults).
struct light_model {
  glm::dvec3 ambient{0.2};
};

// The lit colour of a vertex with eye-space normal `normal` (normalised here, as with
// GL_NORMALIZE), each component clamped to [0, 1]. At most max_lights lights; a zero normal
// gets no diffuse or specular term. Blinn-Phong, as in the GL 1.1 specification (2.13.1):
//   c = e + a * A + sum_i [ a * a_i + max(0, n.L_i) d * d_i + f_i max(0, n.h_i)^s  s_m * s_i ]
// with L_i the unit direction towards light i, h_i = normalise(L_i + (0, 0, 1)), f_i = 1 if
// n.L_i > 0 else 0.
glm::dvec3 light_vertex(const light_material& m, const light_model& model, std::span<const light_source> lights,
                        const glm::dvec3& normal);

}  // namespace tailor::host
