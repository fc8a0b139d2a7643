// OpenGL 1.1 fixed-function vertex lighting (docs/gv-model.md, docs/gl.md): per-vertex RGB from
// up to eight lights, directional or positional with attenuation and spot, a material and the
// global ambient, evaluated in eye space.
#pragma once

#include <glm/glm.hpp>

#include <span>

namespace tailor::host {

// GL_MAX_LIGHTS: the least the GL 1.1 specification allows, and what an OpenGL front end offers.
constexpr int max_lights = 8;

// A light in eye space; GL's defaults for GL_LIGHT0. Directional (GL: a position with w = 0):
// `direction` points towards the light and need not be unit length. Positional: at `position`,
// attenuated by 1 / (constant + linear d + quadratic d^2) at distance d, and with a cutoff
// below 180 degrees a spot along `spot_direction`.
struct light_source {
  glm::dvec3 direction{0, 0, 1};
  glm::dvec3 ambient{0};
  glm::dvec3 diffuse{1};
  glm::dvec3 specular{1};
  bool positional = false;
  glm::dvec3 position{0};
  double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
  glm::dvec3 spot_direction{0, 0, -1};
  double spot_exponent = 0, spot_cutoff = 180;  // degrees; 180: no spot
};

// GL's material state, front face; GL's defaults.
struct light_material {
  glm::dvec3 ambient{0.2};
  glm::dvec3 diffuse{0.8};
  glm::dvec3 specular{0};
  glm::dvec3 emission{0};
  double shininess = 0;  // 0..128
};

// GL_LIGHT_MODEL_AMBIENT and GL_LIGHT_MODEL_LOCAL_VIEWER (GL's defaults: an infinite viewer).
// Two-sided lighting is the caller's: it lights a back face with the back material and the
// normal reversed.
struct light_model {
  glm::dvec3 ambient{0.2};
  bool local_viewer = false;
};

// The lit colour of a vertex with eye-space normal `normal` (normalised here, as with
// GL_NORMALIZE), each component clamped to [0, 1]. At most max_lights lights; a zero normal
// gets no diffuse or specular term. Blinn-Phong, as in the GL 1.1 specification (2.13.1):
//   c = e + a * A + sum_i [ a * a_i + max(0, n.L_i) d * d_i + f_i max(0, n.h_i)^s  s_m * s_i ]
// with L_i the unit direction towards light i, h_i = normalise(L_i + (0, 0, 1)), f_i = 1 if
// n.L_i > 0 else 0.
glm::dvec3 light_vertex(const light_material& m, const light_model& model, std::span<const light_source> lights,
                        const glm::dvec3& normal);

// The same for a vertex at eye-space `position` (for positional lights, spots and a local
// viewer); the normal is used as given unless `normalise` (GL_NORMALIZE), as GL does:
//   c = e + a * A + sum_i att_i spot_i [ a * a_i + max(0, n.L_i) d * d_i + f_i max(0, n.h_i)^s  s_m * s_i ]
// with h_i = normalise(L_i + V), V the unit direction towards the eye (0, 0, 1 for an
// infinite viewer).
glm::dvec3 light_vertex_at(const light_material& m, const light_model& model, std::span<const light_source> lights,
                           const glm::dvec3& normal, const glm::dvec3& position, bool normalise);

}  // namespace tailor::host
