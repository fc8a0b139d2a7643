// GL 1.1 vertex lighting against values computed by hand from the specification's formula.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host/lighting.hpp"

namespace {

using tailor::host::light_material;
using tailor::host::light_model;
using tailor::host::light_source;
using tailor::host::light_vertex;

void expect_near(const glm::dvec3& got, const glm::dvec3& want) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << "component " << k;
}

}  // namespace

TEST(Lighting, GlDefaultsWithoutLights) {
  // e + a_m * A = 0 + 0.2 * 0.2.
  expect_near(light_vertex({}, {}, {}, {0, 0, 1}), glm::dvec3(0.04));
}

TEST(Lighting, AmbientDiffuseSpecularByHand) {
  light_material m;
  m.ambient = {0.1, 0.2, 0.3};
  m.diffuse = {0.5, 0.6, 0.7};
  m.specular = {0.4, 0.4, 0.4};
  m.emission = {0.05, 0, 0};
  m.shininess = 2;
  light_model model;
  model.ambient = {0.5, 0.5, 0.5};
  light_source l;
  l.direction = {0, 3, 4};  // not unit length: |L| = 5, L = (0, 0.6, 0.8)
  l.ambient = {0.2, 0.2, 0.2};
  l.diffuse = {1, 0.5, 1};
  l.specular = {1, 1, 0.5};
  const std::vector<light_source> lights{l};
  // n = (0, 0, 1): n.L = 0.8. h = normalise((0, 0.6, 1.8)) = (0, 0.6, 1.8) / sqrt(3.6),
  // n.h = 1.8 / sqrt(3.6), (n.h)^2 = 3.24 / 3.6 = 0.9.
  const glm::dvec3 want = glm::dvec3(0.05, 0, 0) + m.ambient * 0.5 + m.ambient * 0.2 + 0.8 * m.diffuse * l.diffuse +
                          0.9 * m.specular * l.specular;
  expect_near(light_vertex(m, model, lights, {0, 0, 2}), want);  // the normal is normalised
  // By the numbers: red 0.05 + 0.05 + 0.02 + 0.4 + 0.36 = 0.88.
  EXPECT_NEAR(light_vertex(m, model, lights, {0, 0, 1}).r, 0.88, 1e-12);
}

TEST(Lighting, FacingAwayGetsNoDiffuseOrSpecular) {
  light_material m;
  m.specular = glm::dvec3(1);
  m.shininess = 0;  // (n.h)^0 = 1 would light everything if f_i were not 0 behind the surface
  light_source l;
  l.direction = {0, 0, -1};
  const std::vector<light_source> lights{l};
  expect_near(light_vertex(m, {}, lights, {0, 0, 1}), glm::dvec3(0.04));
  // Grazing (n.L = 0) is behind too.
  l.direction = {1, 0, 0};
  expect_near(light_vertex(m, {}, std::vector<light_source>{l}, {0, 0, 1}), glm::dvec3(0.04));
}

TEST(Lighting, SpecularFollowsTheInfiniteViewer) {
  // Light along +x; n between light and eye (the half vector): full highlight, exponent
  // irrelevant; n.L = cos 45.
  light_material m;
  m.ambient = glm::dvec3(0);
  m.diffuse = glm::dvec3(0.5);
  m.specular = glm::dvec3(0.25);
  m.shininess = 128;
  light_source l;
  l.direction = {1, 0, 0};
  const std::vector<light_source> lights{l};
  const double c = std::sqrt(0.5);
  expect_near(light_vertex(m, {}, lights, {1, 0, 1}), glm::dvec3(0.5 * c + 0.25));
  // Tilted off the half vector by 10 degrees: cos(10 deg)^128 of the highlight.
  const double a = (45.0 - 10.0) * M_PI / 180;
  const glm::dvec3 n(std::sin(a), 0, std::cos(a));
  const double nl = std::sin(a), nh = std::cos(10.0 * M_PI / 180);
  expect_near(light_vertex(m, {}, lights, n), glm::dvec3(0.5 * nl + 0.25 * std::pow(nh, 128)));
}

TEST(Lighting, SumsLightsAndClamps) {
  light_material m;
  m.diffuse = glm::dvec3(0.8, 0.4, 0.1);
  light_source l;
  l.direction = {0, 0, 1};
  l.specular = glm::dvec3(0);
  std::vector<light_source> lights(3, l);
  // 0.04 + 3 * (0.8, 0.4, 0.1): red and green clamp at 1.
  expect_near(light_vertex(m, {}, lights, {0, 0, 1}), glm::dvec3(1, 1, 0.34));
  lights.resize(9, l);
  EXPECT_THROW(light_vertex(m, {}, lights, {0, 0, 1}), std::invalid_argument);
}

TEST(Lighting, ZeroNormalAndLightBehindTheViewer) {
  light_material m;
  m.specular = glm::dvec3(1);
  light_source l;
  l.direction = {0, 0, 1};
  // A zero normal: ambient terms only.
  expect_near(light_vertex(m, {}, std::vector<light_source>{l}, {0, 0, 0}), glm::dvec3(0.04));
  // n faces the light at (0, 0, -1), which is straight behind the viewer: L + eye = 0, no
  // half vector, so diffuse only.
  l.direction = {0, 0, -1};
  expect_near(light_vertex(m, {}, std::vector<light_source>{l}, {0, 0, -1}), glm::dvec3(0.04 + 0.8));
}
