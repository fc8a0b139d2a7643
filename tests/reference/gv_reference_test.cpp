// The gv reference renderer against analytic expectations: a full-screen lit, textured quad,
// depth order, perspective-correct texture, sampling, clipping; and the built-in scene's
// frames 0, 30 and 59, written as PNGs to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "host/scene.hpp"
#include "reference/gv_reference.hpp"

namespace {

namespace host = tailor::host;
namespace ref = tailor::reference;

host::texture rgba_texture(int width, int height, const std::vector<std::array<int, 3>>& texels) {
  host::texture t{"t", width, height, {}, {}};
  for (const auto& c : texels) t.rgba.insert(t.rgba.end(), {static_cast<std::uint8_t>(c[0]), static_cast<std::uint8_t>(c[1]), static_cast<std::uint8_t>(c[2]), 255});
  return t;
}

std::array<int, 3> pixel(const host::rgb_image& img, int x, int y) {
  const auto* p = img.at(x, y);
  return {p[0], p[1], p[2]};
}

}  // namespace

TEST(GvReference, FullScreenTexturedLitQuad) {
  // The camera at z = -1 looks along +z at the front face (z = 0) of a 4 m box: with a 90
  // degree field of view the face spans +-4/3 m by +-1 m on screen and covers it. The light
  // comes from the camera: n.L = n.h = 1.
  const auto s = host::parse_scene(R"(pipeline gv
camera fov 90 near 0.5 far 10
key 0 pos 0 0 -1 target 0 0 0
light_model ambient 0.2 0.2 0.2
light l direction 0 0 -1
texture c checker 2 2 1 255 255 255 128 64 32
material m ambient 0.2 0.2 0.2 diffuse 0.5 0.4 0.3 specular 0.1 0.1 0.1 shininess 10 texture c filter nearest
object b box size 4 4 4 at 0 0 2 texels_per_metre 3 material m
)",
                                   "quad.scene", ".");
  const auto f = ref::render_gv(s, 0);
  EXPECT_EQ(f.image.width, 512);
  EXPECT_EQ(f.image.height, 384);
  EXPECT_EQ(f.stats.covered, 512 * 384);
  // e + a*A + d*1 + s*1 = 0.04 + (0.5, 0.4, 0.3) + 0.1.
  const glm::dvec3 lit(0.64, 0.54, 0.44);
  int checked = 0;
  for (int y = 0; y < 384; ++y) {
    for (int x = 0; x < 512; ++x) {
      // Pixel centre to the face: screen right is world -x (glm::lookAt along +z).
      const double wx = -((x + 0.5) / 256 - 1) * 4.0 / 3, wy = 1 - (y + 0.5) / 192;
      // The box's front quad is a b c d = (-2, -2) (-2, 2) (2, 2) (2, -2) in (x, y)
      // (host/primitives.cpp): u runs along a-b (+y from y = -2), v along a-d (+x from
      // x = -2), 3 texels a metre.
      const double u = (wy + 2) * 3, v = (wx + 2) * 3;
      if (std::fabs(u - std::round(u)) < 1e-6 || std::fabs(v - std::round(v)) < 1e-6) continue;
      const bool odd = (static_cast<int>(std::floor(u)) + static_cast<int>(std::floor(v))) % 2 != 0;
      const glm::dvec3 tex = odd ? glm::dvec3(128, 64, 32) / 255.0 : glm::dvec3(1);
      const glm::dvec3 want = glm::round(lit * tex * 255.0);
      const auto got = pixel(f.image, x, y);
      ASSERT_EQ(got, (std::array<int, 3>{int(want.r), int(want.g), int(want.b)})) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 512 * 384 * 9 / 10);
}

namespace {
// A triangle in clip space with w = 1 (screen = NDC) of one colour, untextured.
ref::gv_triangle flat(glm::dvec2 a, glm::dvec2 b, glm::dvec2 c, double z, glm::dvec3 colour) {
  ref::gv_triangle t;
  t.v[0] = {{a, z, 1}, colour, {0, 0}};
  t.v[1] = {{b, z, 1}, colour, {0, 0}};
  t.v[2] = {{c, z, 1}, colour, {0, 0}};
  return t;
}
}  // namespace

TEST(GvReference, DepthOrderOfOverlappingTriangles) {
  const glm::dvec3 red(1, 0, 0), green(0, 1, 0), blue(0, 0, 1);
  // Green is nearer (smaller z) than red; they overlap in the middle of the screen.
  const auto far_red = flat({-1, -1}, {0.5, -1}, {-1, 0.5}, 0.5, red);
  const auto near_green = flat({-0.5, -0.5}, {1, -0.5}, {-0.5, 1}, -0.2, green);
  for (const bool red_first : {true, false}) {
    const std::vector<ref::gv_triangle> tris = red_first ? std::vector{far_red, near_green} : std::vector{near_green, far_red};
    const auto f = ref::rasterise(tris, blue, 64, 64);
    EXPECT_EQ(pixel(f.image, 22, 43), (std::array<int, 3>{0, 255, 0})) << red_first;  // in both
    EXPECT_EQ(pixel(f.image, 4, 60), (std::array<int, 3>{255, 0, 0})) << red_first;   // red only (y down)
    EXPECT_EQ(pixel(f.image, 50, 41), (std::array<int, 3>{0, 255, 0})) << red_first;  // green only
    EXPECT_EQ(pixel(f.image, 60, 4), (std::array<int, 3>{0, 0, 255})) << red_first;   // neither
  }
  // GL_LESS: a second triangle at the same depth does not replace the first.
  const auto same = flat({-1, -1}, {1, -1}, {-1, 1}, 0, red);
  auto also = same;
  for (auto& v : also.v) v.colour = green;
  const auto f = ref::rasterise(std::vector{same, also}, blue, 16, 16);
  EXPECT_EQ(pixel(f.image, 2, 12), (std::array<int, 3>{255, 0, 0}));
  // Back faces (clockwise on screen) are culled.
  auto back = same;
  std::swap(back.v[1], back.v[2]);
  const auto g = ref::rasterise(std::vector{back}, blue, 16, 16);
  EXPECT_EQ(g.stats.back_facing, 1);
  EXPECT_EQ(g.stats.covered, 0);
}

TEST(GvReference, PerspectiveCorrectTexture) {
  // A plane slanted away: its bottom edge at w = 1, its top at w = 4, across the screen. u runs
  // 0..255 from bottom to top over a ramp texture whose texel i has red i, so each pixel's
  // red is floor(u) at its centre.
  std::vector<std::array<int, 3>> ramp;
  for (int i = 0; i < 256; ++i) ramp.push_back({i, 0, 0});
  const auto tex = rgba_texture(256, 1, ramp);
  const double w_near = 1, w_far = 4;
  auto corner = [&](double x, double top) {
    const double w = top ? w_far : w_near;
    return ref::gv_vertex{{x * w, (top ? 1 : -1) * w, 0, w}, glm::dvec3(1), {top ? 256.0 : 0.0, 0.5}};
  };
  std::vector<ref::gv_triangle> tris(2);
  tris[0].v[0] = corner(-1, 0), tris[0].v[1] = corner(1, 0), tris[0].v[2] = corner(1, 1);
  tris[1].v[0] = corner(-1, 0), tris[1].v[1] = corner(1, 1), tris[1].v[2] = corner(-1, 1);
  for (auto& t : tris) {
    t.texture = &tex;
    t.wrap = host::texture_wrap::clamp;
    t.filter = host::texture_filter::nearest;
  }
  const int size = 128;
  const auto f = ref::rasterise(tris, glm::dvec3(0), size, size);
  EXPECT_EQ(f.stats.covered, size * size);
  double largest_affine_error = 0;
  for (int y = 0; y < size; ++y) {
    // s: 0 at the bottom edge, 1 at the top, linear on the screen.
    const double s = 1 - (y + 0.5) / size;
    const double u = 256 * (s / w_far) / ((1 - s) / w_near + s / w_far);
    const double affine = 256 * s;
    largest_affine_error = std::max(largest_affine_error, std::fabs(u - affine));
    if (std::fabs(u - std::round(u)) < 1e-6) continue;
    for (int x : {3, 64, 120}) EXPECT_EQ(pixel(f.image, x, y)[0], static_cast<int>(std::floor(u))) << y;
  }
  // The check can tell: affine interpolation would be off by far more than a texel.
  EXPECT_GT(largest_affine_error, 60);
}

TEST(GvReference, SamplingNearestBilinearRepeatClamp) {
  const auto t = rgba_texture(2, 2, {{0, 0, 0}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}});
  using host::texture_filter;
  using host::texture_wrap;
  auto near = [](glm::dvec3 a, glm::dvec3 b) { return glm::length(a - b) < 1e-12; };
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::repeat, texture_filter::nearest, {1.7, 0.2}), {1, 0, 0}));
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::repeat, texture_filter::nearest, {-0.3, 1.2}), {0, 0, 1}));  // wraps to texel (1, 1)
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::clamp, texture_filter::nearest, {-0.3, 1.2}), {0, 1, 0}));   // clamps to (0, 1)
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::clamp, texture_filter::nearest, {9, -9}), {1, 0, 0}));
  // Bilinear: a texel centre is that texel; the middle is the mean of four.
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::repeat, texture_filter::bilinear, {0.5, 0.5}), {0, 0, 0}));
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::repeat, texture_filter::bilinear, {1, 1}), glm::dvec3(0.25)));
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::repeat, texture_filter::bilinear, {1.5, 0.75}), {0.75, 0, 0.25}));
  // At the edge: repeat blends with the far side, clamp with the edge texel itself.
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::repeat, texture_filter::bilinear, {0, 0.5}), {0.5, 0, 0}));
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::clamp, texture_filter::bilinear, {0, 0.5}), {0, 0, 0}));
  EXPECT_TRUE(near(ref::sample(t, texture_wrap::clamp, texture_filter::bilinear, {2, 2}), {0, 0, 1}));
  host::texture grey{"ir", 2, 2, {1, 2, 3, 4}, {}};
  EXPECT_THROW(ref::sample(grey, texture_wrap::repeat, texture_filter::nearest, {0, 0}), std::invalid_argument);
}

TEST(GvReference, NearPlaneClipping) {
  // A floor under the camera that runs behind it: clipped at the near plane, it fills the
  // lower half of the screen and nothing above the horizon.
  const auto s = host::parse_scene(R"(pipeline gv
camera fov 60 near 0.1 far 1000
key 0 pos 0 1 0 target 0 1 10
light l direction 0 1 0
material m emission 1 1 1
object floor box size 2000 0.001 2000 at 0 0 0 material m
)",
                                   "floor.scene", ".");
  const auto f = ref::render_gv(s, 0, 64, 48);
  EXPECT_GT(f.stats.clipped, 0);
  for (int x = 0; x < 64; ++x) {
    EXPECT_EQ(pixel(f.image, x, 47), (std::array<int, 3>{255, 255, 255})) << x;
    EXPECT_EQ(pixel(f.image, x, 20), (std::array<int, 3>{0, 0, 0})) << x;
  }
}

TEST(GvReference, BuiltinFramesZeroThirtyFiftyNine) {
  const auto s = host::builtin_gv_plot();
  const auto dir = std::filesystem::path(TAILOR_BINARY_DIR) / "gv_frames";
  std::filesystem::create_directories(dir);
  std::vector<ref::gv_stats> stats;
  for (int frame : {0, 30, 59}) {
    const auto f = ref::render_gv(s, frame);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.png", frame);
    host::write_png_rgb((dir / name).string(), f.image);
    EXPECT_EQ(host::read_png_rgb((dir / name).string()).pixels, f.image.pixels) << frame;
    stats.push_back(f.stats);
    std::printf("frame %d: %lld triangles drawn, %lld back-facing, %lld fragments, %lld pixels covered; %s\n", frame,
                f.stats.drawn, f.stats.back_facing, f.stats.fragments, f.stats.covered, (dir / name).c_str());
  }
  const long long screen = 512 * 384;
  // Near: the screen is covered (fill-limited). Far: small (setup-limited), most triangles tiny.
  EXPECT_GT(stats[1].covered, screen * 98 / 100);
  for (int k : {0, 2}) {
    EXPECT_LT(stats[k].covered, screen / 3) << k;
    EXPECT_GT(stats[k].covered, screen / 50) << k;
    EXPECT_GT(stats[1].fragments, 4 * stats[k].fragments) << k;
    EXPECT_GT(stats[k].drawn, 8000) << k;
  }
}
