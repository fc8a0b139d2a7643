// GL 1.1 vertex lighting in double precision: directional lights, infinite viewer.
#include "host/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tailor::host {

glm::dvec3 light_vertex(const light_material& m, const light_model& model, std::span<const light_source> lights,
                        const glm::dvec3& normal) {
  if (lights.size() > static_cast<std::size_t>(max_lights)) throw std::invalid_argument("light_vertex: more than 8 lights");
  glm::dvec3 c = m.emission + m.ambient * model.ambient;
  const double length = glm::length(normal);
  const glm::dvec3 n = length > 0 ? normal / length : glm::dvec3(0);
  // The infinite viewer: the direction towards the eye is +z in eye space for every vertex.
  const glm::dvec3 eye(0, 0, 1);
  for (const auto& l : lights) {
    c += m.ambient * l.ambient;
    const double dl = glm::length(l.direction);
    if (!(dl > 0)) continue;  // no direction: only the ambient term
    const glm::dvec3 to_light = l.direction / dl;
    const double diffuse = glm::dot(n, to_light);
    if (!(diffuse > 0)) continue;
    c += diffuse * m.diffuse * l.diffuse;
    // A light straight behind the viewer has no half vector: no highlight is seen from there.
    const glm::dvec3 sum = to_light + eye;
    const double sl = glm::length(sum);
    if (!(sl > 0)) continue;
    // pow(0, 0) = 1: with shininess 0 the highlight covers the lit side, as in GL.
    c += std::pow(std::max(0.0, glm::dot(n, sum / sl)), m.shininess) * m.specular * l.specular;
  }
  return glm::clamp(c, glm::dvec3(0), glm::dvec3(1));
}

}  // namespace tailor::host
