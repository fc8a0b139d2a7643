// GL 1.1 vertex lighting in double precision: directional lights, infinite viewer.
#include "host/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tailor::host {

glm::dvec3 light_vertex(const light_material& m, const light_model& model, std::span<const light_source> lights,
                        const glm::dvec3& normal) {
  return light_vertex_at(m, model, lights, normal, glm::dvec3(0), true);
}

glm::dvec3 light_vertex_at(const light_material& m, const light_model& model, std::span<const light_source> lights,
                           const glm::dvec3& normal, const glm::dvec3& position, bool normalise) {
  if (lights.size() > static_cast<std::size_t>(max_lights)) throw std::invalid_argument("light_vertex: more than 8 lights");
  glm::dvec3 c = m.emission + m.ambient * model.ambient;
  const double length = glm::length(normal);
  const glm::dvec3 n = !normalise ? normal : length > 0 ? normal / length : glm::dvec3(0);
  // The infinite viewer: the direction towards the eye is +z in eye space for every vertex.
  const double eye_distance = glm::length(position);
  const glm::dvec3 eye = model.local_viewer && eye_distance > 0 ? -position / eye_distance : glm::dvec3(0, 0, 1);
  for (const auto& l : lights) {
    // k: attenuation times spot. Exactly 1 for a directional light without a spot, so that
    // each term below is the same number as without it.
    double k = 1;
    glm::dvec3 to_light(0);
    if (l.positional) {
      const glm::dvec3 d = l.position - position;
      const double dist = glm::length(d);
      if (dist > 0) to_light = d / dist;
      k = 1 / (l.constant_attenuation + l.linear_attenuation * dist + l.quadratic_attenuation * dist * dist);
    } else {
      const double dl = glm::length(l.direction);
      if (dl > 0) to_light = l.direction / dl;
    }
    if (l.spot_cutoff != 180) {
      const double sd = glm::length(l.spot_direction);
      const double along = sd > 0 ? glm::dot(-to_light, l.spot_direction / sd) : 0;
      k = along < std::cos(glm::radians(l.spot_cutoff)) ? 0 : k * std::pow(std::max(0.0, along), l.spot_exponent);
    }
    if (!(k > 0)) continue;
    c += k == 1 ? m.ambient * l.ambient : k * (m.ambient * l.ambient);
    if (to_light == glm::dvec3(0)) continue;  // no direction: only the ambient term
    const double diffuse = glm::dot(n, to_light);
    if (!(diffuse > 0)) continue;
    c += k == 1 ? diffuse * m.diffuse * l.diffuse : k * (diffuse * m.diffuse * l.diffuse);
    // A light straight behind the viewer has no half vector: no highlight is seen from there.
    const glm::dvec3 sum = to_light + eye;
    const double sl = glm::length(sum);
    if (!(sl > 0)) continue;
    // pow(0, 0) = 1: with shininess 0 the highlight covers the lit side, as in GL.
    const glm::dvec3 specular = std::pow(std::max(0.0, glm::dot(n, sum / sl)), m.shininess) * m.specular * l.specular;
    c += k == 1 ? specular : k * specular;
  }
  return glm::clamp(c, glm::dvec3(0), glm::dvec3(1));
}

}  // namespace tailor::host
