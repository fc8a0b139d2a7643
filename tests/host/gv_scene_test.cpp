// The gv scene statements, textures and primitives: each statement parses to what docs/scene.md
// says, and each malformed input gets an error that names the file and the line.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include "host/primitives.hpp"
#include "host/quantise.hpp"
#include "host/scene.hpp"

namespace {

using tailor::host::parse_scene;
using tailor::host::scene_error;
namespace host = tailor::host;

const std::string gv_minimal =
    "pipeline gv\nkey 0 pos 0 5 -20 target 0 0 0\nmaterial m\nobject b box size 1 1 1 material m\n";

std::string error_of(const std::string& text, const std::string& dir = ".") {
  try {
    parse_scene(text, "bad.scene", dir);
  } catch (const scene_error& e) {
    return e.what();
  }
  return "(no error)";
}

// Writes an 8-bit image of `channels` channels whose texel (x, y) channel c is 10 * x + y + 100 * c.
std::filesystem::path write_image(const std::string& name, int width, int height, int channels) {
  const auto dir = std::filesystem::temp_directory_path() / "tailor_gv_scene_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::vector<std::uint8_t> pixels;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) pixels.push_back(static_cast<std::uint8_t>((10 * x + y + 100 * c) & 0xff));
  auto out = OIIO::ImageOutput::create(path.string());
  OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // the values as they are, not premultiplied
  EXPECT_TRUE(out && out->open(path.string(), spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close());
  return path;
}

}  // namespace

TEST(GvScene, PipelineStatement) {
  EXPECT_EQ(parse_scene(gv_minimal, "a.scene", ".").pipeline, host::pipeline_kind::gv);
  EXPECT_EQ(parse_scene("scene x\npipeline ir\nkey 0 pos 0 5 -20 target 0 0 0\nmaterial m\nobject b box material m\n", "a.scene", ".").pipeline,
            host::pipeline_kind::ir);
  // Without the statement a scene is ir, as every scene before it.
  EXPECT_EQ(host::builtin_ir_flyby().pipeline, host::pipeline_kind::ir);
  EXPECT_EQ(error_of("pipeline xr\n"), "bad.scene:1: unknown pipeline 'xr' (ir, gv)");
  EXPECT_EQ(error_of("pipeline\n"), "bad.scene:1: 'pipeline' needs ir or gv");
  EXPECT_EQ(error_of("pipeline gv fast\n"), "bad.scene:1: unexpected 'fast' after the pipeline");
  EXPECT_EQ(error_of("frames 3\npipeline gv\n"), "bad.scene:2: 'pipeline' must come before every statement but 'scene', once");
  EXPECT_EQ(error_of("pipeline gv\npipeline gv\n"), "bad.scene:2: 'pipeline' must come before every statement but 'scene', once");
}

TEST(GvScene, StatementsOfTheOtherPipelineAreErrors) {
  const std::string ir = "key 0 pos 0 5 -20 target 0 0 0\nmaterial m\nobject b box size 1 1 1 material m\n";
  EXPECT_EQ(error_of(ir + "light sun direction 0 1 0\n"),
            "bad.scene:4: 'light' is for the gv pipeline: the scene needs 'pipeline gv' before it");
  EXPECT_EQ(error_of(ir + "background 0 0 0\n"),
            "bad.scene:4: 'background' is for the gv pipeline: the scene needs 'pipeline gv' before it");
  EXPECT_EQ(error_of(ir + "light_model ambient 0 0 0\n"),
            "bad.scene:4: 'light_model' is for the gv pipeline: the scene needs 'pipeline gv' before it");
  EXPECT_EQ(error_of(ir + "material n diffuse 1 0 0\n"),
            "bad.scene:4: material option 'diffuse' is for the gv pipeline: the scene needs 'pipeline gv' before it");
  EXPECT_EQ(error_of(gv_minimal + "heat h at 0 0 0\n"), "bad.scene:5: 'heat' is for the ir pipeline, and this scene is gv");
  EXPECT_EQ(error_of(gv_minimal + "radiance sky 3\n"), "bad.scene:5: 'radiance' is for the ir pipeline, and this scene is gv");
  EXPECT_EQ(error_of(gv_minimal + "sensor seed 3\n"), "bad.scene:5: 'sensor' is for the ir pipeline, and this scene is gv");
  EXPECT_EQ(error_of(gv_minimal + "material n emissivity 0.5\n"),
            "bad.scene:5: material option 'emissivity' is for the ir pipeline, and this scene is gv");
}

TEST(GvScene, Materials) {
  const auto s = parse_scene(gv_minimal + "texture t checker 4 4 1 0 0 0 255 255 255\n"
                             "material n ambient 0.1 0.2 0.3 diffuse 0.4 0.5 0.6 specular 0.7 0.8 0.9 emission 1 0 0.5 "
                             "shininess 100 texture t wrap clamp filter nearest\n",
                             "a.scene", ".");
  const auto& d = s.materials[0];  // GL's defaults
  EXPECT_EQ(d.colour.ambient, glm::dvec3(0.2));
  EXPECT_EQ(d.colour.diffuse, glm::dvec3(0.8));
  EXPECT_EQ(d.colour.specular, glm::dvec3(0));
  EXPECT_EQ(d.colour.emission, glm::dvec3(0));
  EXPECT_EQ(d.colour.shininess, 0);
  EXPECT_EQ(d.wrap, host::texture_wrap::repeat);
  EXPECT_EQ(d.filter, host::texture_filter::bilinear);
  EXPECT_EQ(d.texture, -1);
  const auto& m = s.materials[1];
  EXPECT_EQ(m.colour.ambient, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(m.colour.diffuse, glm::dvec3(0.4, 0.5, 0.6));
  EXPECT_EQ(m.colour.specular, glm::dvec3(0.7, 0.8, 0.9));
  EXPECT_EQ(m.colour.emission, glm::dvec3(1, 0, 0.5));
  EXPECT_EQ(m.colour.shininess, 100);
  EXPECT_EQ(m.texture, 0);
  EXPECT_EQ(m.wrap, host::texture_wrap::clamp);
  EXPECT_EQ(m.filter, host::texture_filter::nearest);
  EXPECT_EQ(error_of(gv_minimal + "material n diffuse 1.5 0 0\n"), "bad.scene:5: a diffuse colour must be in 0..1, got 1.5");
  EXPECT_EQ(error_of(gv_minimal + "material n ambient 0 -0.1 0\n"), "bad.scene:5: an ambient colour must be in 0..1, got -0.1");
  EXPECT_EQ(error_of(gv_minimal + "material n specular 0 0\n"), "bad.scene:5: 'material' needs a specular colour");
  EXPECT_EQ(error_of(gv_minimal + "material n emission 0 0 x\n"),
            "bad.scene:5: 'material' expects a number for an emission colour, got 'x'");
  EXPECT_EQ(error_of(gv_minimal + "material n shininess 129\n"), "bad.scene:5: shininess must be in 0..128, got 129");
  EXPECT_EQ(error_of(gv_minimal + "material n wrap mirror\n"), "bad.scene:5: unknown wrap 'mirror' (repeat, clamp)");
  EXPECT_EQ(error_of(gv_minimal + "material n filter trilinear\n"), "bad.scene:5: unknown filter 'trilinear' (nearest, bilinear)");
  EXPECT_EQ(error_of(gv_minimal + "material n shine 3\n"),
            "bad.scene:5: unknown material option 'shine' (ambient, diffuse, specular, emission, shininess, texture, wrap, filter)");
}

TEST(GvScene, LightsLightModelAndBackground) {
  const auto s = parse_scene(gv_minimal + "light sun direction 0 3 4 ambient 0.1 0.1 0.1 diffuse 0.9 0.8 0.7 specular 0.5 0.5 0.5\n"
                             "light fill direction -1 0 0\nlight_model ambient 0.3 0.2 0.1\nbackground 0.1 0.2 0.3\n",
                             "a.scene", ".");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].name, "sun");
  EXPECT_NEAR(s.lights[0].light.direction.y, 0.6, 1e-15);  // normalised
  EXPECT_NEAR(s.lights[0].light.direction.z, 0.8, 1e-15);
  EXPECT_EQ(s.lights[0].light.ambient, glm::dvec3(0.1));
  EXPECT_EQ(s.lights[0].light.diffuse, glm::dvec3(0.9, 0.8, 0.7));
  EXPECT_EQ(s.lights[0].light.specular, glm::dvec3(0.5));
  // GL_LIGHT0's defaults.
  EXPECT_EQ(s.lights[1].light.ambient, glm::dvec3(0));
  EXPECT_EQ(s.lights[1].light.diffuse, glm::dvec3(1));
  EXPECT_EQ(s.lights[1].light.specular, glm::dvec3(1));
  EXPECT_EQ(s.lighting.ambient, glm::dvec3(0.3, 0.2, 0.1));
  EXPECT_EQ(s.background, glm::dvec3(0.1, 0.2, 0.3));
  EXPECT_EQ(parse_scene(gv_minimal, "a.scene", ".").lighting.ambient, glm::dvec3(0.2));  // GL's default

  EXPECT_EQ(error_of(gv_minimal + "light sun ambient 0 0 0\n"), "bad.scene:5: a light needs 'direction x y z'");
  EXPECT_EQ(error_of(gv_minimal + "light sun direction 0 0 0\n"), "bad.scene:5: a light's direction must not be zero");
  EXPECT_EQ(error_of(gv_minimal + "light sun direction 0 2e6 0\n"), "bad.scene:5: a direction must be in -1000000..1000000, got 2000000");
  EXPECT_EQ(error_of(gv_minimal + "light sun direction 0 1 0 diffuse 2 0 0\n"), "bad.scene:5: a diffuse colour must be in 0..1, got 2");
  EXPECT_EQ(error_of(gv_minimal + "light sun direction 0 1 0 colour 1 1 1\n"),
            "bad.scene:5: unknown light option 'colour' (direction, ambient, diffuse, specular)");
  EXPECT_EQ(error_of(gv_minimal + "light sun direction 0 1 0\nlight sun direction 1 0 0\n"), "bad.scene:6: light 'sun' is defined twice");
  std::string eight = gv_minimal;
  for (int i = 0; i < 8; ++i) eight += "light l" + std::to_string(i) + " direction 0 1 0\n";
  EXPECT_EQ(parse_scene(eight, "a.scene", ".").lights.size(), 8u);
  EXPECT_EQ(error_of(eight + "light l8 direction 0 1 0\n"), "bad.scene:13: a scene has at most 8 lights");
  EXPECT_EQ(error_of(gv_minimal + "light_model local_viewer 1\n"), "bad.scene:5: unknown light_model option 'local_viewer' (ambient)");
  EXPECT_EQ(error_of(gv_minimal + "light_model ambient 0 0 3\n"), "bad.scene:5: an ambient colour must be in 0..1, got 3");
  EXPECT_EQ(error_of(gv_minimal + "background 0 0\n"), "bad.scene:5: 'background' needs a background colour");
  EXPECT_EQ(error_of(gv_minimal + "background 0 0 0 0\n"), "bad.scene:5: unexpected '0' after the background colour");
}

TEST(GvScene, GeneratedTextures) {
  const auto s = parse_scene(gv_minimal + "texture c checker 4 2 1 10 20 30 40 50 60\ntexture g grid 8 8 4 2 255 255 255 0 0 0\n",
                             "a.scene", ".");
  const auto& c = s.textures[0];
  EXPECT_EQ(c.width, 4);
  EXPECT_EQ(c.height, 2);
  EXPECT_TRUE(c.texels.empty());
  ASSERT_EQ(c.rgba.size(), 4u * 8);
  // Row 0: low, high, low, high; row 1 starts high. Alpha 255.
  EXPECT_EQ(std::vector<int>(c.rgba.begin(), c.rgba.begin() + 8), (std::vector<int>{10, 20, 30, 255, 40, 50, 60, 255}));
  EXPECT_EQ(c.rgba[4 * 4], 40);
  // Grid lines two texels wide centred on the cell boundaries (texels 3, 4 and 7, 0).
  const auto& g = s.textures[1];
  auto line = [&](int x, int y) { return g.rgba[4 * static_cast<std::size_t>(y * 8 + x)] == 0; };
  for (int x = 0; x < 8; ++x) EXPECT_EQ(line(x, 1), x == 0 || x == 3 || x == 4 || x == 7) << x;
  for (int x = 0; x < 8; ++x) EXPECT_TRUE(line(x, 0)) << x;
  // An ir scene's checker is still one channel.
  const auto ir = parse_scene("key 0 pos 0 5 -20 target 0 0 0\ntexture t checker 2 2 1 7 9\nmaterial m texture t\nobject b box material m\n",
                              "ir.scene", ".");
  EXPECT_EQ(ir.textures[0].texels, (std::vector<std::uint8_t>{7, 9, 9, 7}));
  EXPECT_TRUE(ir.textures[0].rgba.empty());

  EXPECT_EQ(error_of(gv_minimal + "texture t checker 2048 2 1 0 0 0 0 0 0\n"), "bad.scene:5: width must be an integer in 1..1024, got 2048");
  EXPECT_EQ(error_of(gv_minimal + "texture t checker 12 2 1 0 0 0 0 0 0\n"), "bad.scene:5: texture sides must be powers of two");
  EXPECT_EQ(error_of(gv_minimal + "texture t checker 4 4 1 0 0 256 0 0 0\n"), "bad.scene:5: low texel must be an integer in 0..255, got 256");
  EXPECT_EQ(error_of(gv_minimal + "texture t checker 4 4 1 0 0 0 0 0\n"), "bad.scene:5: 'texture' needs high texel");
  EXPECT_EQ(error_of(gv_minimal + "texture t grid 4 4 2 3 0 0 0 9 9 9\n"), "bad.scene:5: line width must be an integer in 1..2, got 3");
  EXPECT_EQ(error_of(gv_minimal + "texture t noise 4 4\n"), "bad.scene:5: unknown texture kind 'noise' (file, checker, grid)");
  // In ir the limit stays 256.
  EXPECT_EQ(error_of("texture t checker 512 2 1 0 0\n"), "bad.scene:1: width must be an integer in 1..256, got 512");
}

TEST(GvScene, TextureFiles) {
  const auto rgb = write_image("rgb.png", 8, 4, 3);
  const auto rgba = write_image("rgba.png", 4, 4, 4);
  const auto grey = write_image("grey.png", 2, 2, 1);
  const auto dir = rgb.parent_path().string();
  const auto s = parse_scene(gv_minimal + "texture a file rgb.png\ntexture b file rgba.png\ntexture c file grey.png\n", "a.scene", dir);
  const auto& a = s.textures[0];
  EXPECT_EQ(a.width, 8);
  EXPECT_EQ(a.height, 4);
  ASSERT_EQ(a.rgba.size(), 4u * 32);
  // Texel (3, 2): 10 * 3 + 2 = 32 in red, +100 a channel; no alpha in the file: 255.
  EXPECT_EQ(std::vector<int>(a.rgba.begin() + 4 * (2 * 8 + 3), a.rgba.begin() + 4 * (2 * 8 + 3) + 4), (std::vector<int>{32, 132, 232, 255}));
  const auto& b = s.textures[1];
  EXPECT_EQ(std::vector<int>(b.rgba.begin() + 4 * 5, b.rgba.begin() + 4 * 6), (std::vector<int>{11, 111, 211, 55}));  // (1, 1): alpha 311 & 255
  const auto& c = s.textures[2];
  EXPECT_EQ(std::vector<int>(c.rgba.begin() + 4 * 3, c.rgba.end()), (std::vector<int>{11, 11, 11, 255}));

  write_image("odd.png", 6, 4, 3);
  EXPECT_EQ(error_of(gv_minimal + "texture t file odd.png\n", dir),
            "bad.scene:5: texture " + dir + "/odd.png is 6x4; sides must be powers of two up to 1024");
  write_image("big.png", 2048, 2, 3);
  EXPECT_EQ(error_of(gv_minimal + "texture t file big.png\n", dir),
            "bad.scene:5: texture " + dir + "/big.png is 2048x2; sides must be powers of two up to 1024");
  const std::string missing = error_of(gv_minimal + "texture t file none.png\n", dir);
  EXPECT_EQ(missing.rfind("bad.scene:5: cannot read texture image " + dir + "/none.png", 0), 0u) << missing;
  std::ofstream(rgb.parent_path() / "junk.png", std::ios::binary) << "\x89PNG\r\n\x1a\nthis is not a png";
  const std::string junk = error_of(gv_minimal + "texture t file junk.png\n", dir);
  EXPECT_EQ(junk.rfind("bad.scene:5: cannot ", 0), 0u) << junk;
  EXPECT_NE(junk.find("junk.png"), std::string::npos) << junk;
}

TEST(GvScene, HeightfieldAndTorus) {
  const auto s = parse_scene(gv_minimal + "texture g grid 16 16 16 2 255 255 255 0 0 0\nmaterial p texture g\n"
                             "object h heightfield size 4 cells 10 height 2 function sinc colormap jet repeat 3 2 material p\n"
                             "object r torus radius 2 tube 0.5 segments 12 sides 6 repeat 4 1 material p\n"
                             "object q heightfield cells 3 function peaks material m\n",
                             "a.scene", ".");
  const auto& h = s.meshes[1];
  EXPECT_EQ(h.triangles(), 200u);
  EXPECT_TRUE(h.vertex_colours);
  // The centre vertex (5, 5) is the peak: y = 2 sinc(0) = 2, normal up, top of the jet map (dark red).
  const auto& top = h.vertices[5 * 11 + 5];
  EXPECT_NEAR(top.position.y, 2, 1e-12);
  EXPECT_NEAR(top.normal.y, 1, 1e-9);
  EXPECT_NEAR(top.colour.r, 0.5, 1e-12);
  EXPECT_EQ(top.colour.g, 0);
  // Texture coordinates span repeat x the texture's size: 3 * 16 along x, 2 * 16 along z.
  EXPECT_EQ(h.vertices[10].uv, glm::dvec2(48, 0));
  EXPECT_EQ(h.vertices[11 * 11 - 1].uv, glm::dvec2(48, 32));
  EXPECT_EQ(h.vertices[0].position, glm::dvec3(-2, 2 * host::plot_value(host::plot_function::sinc, -1, -1), -2));
  // Counter-clockwise from above: every face normal points up.
  for (std::size_t t = 0; t < h.triangles(); ++t) {
    const auto& a = h.vertices[h.indices[3 * t]].position;
    const auto& b = h.vertices[h.indices[3 * t + 1]].position;
    const auto& c = h.vertices[h.indices[3 * t + 2]].position;
    EXPECT_GT(glm::cross(b - a, c - a).y, 0) << t;
  }
  const auto& r = s.meshes[2];
  EXPECT_EQ(r.triangles(), 2u * 12 * 6);
  EXPECT_FALSE(r.vertex_colours);
  // Every vertex lies on the tube, its normal points away from the tube's centre line, and
  // faces are counter-clockwise seen from outside.
  for (const auto& v : r.vertices) {
    const glm::dvec3 centre = 2.0 * glm::normalize(glm::dvec3(v.position.x, 0, v.position.z));
    EXPECT_NEAR(glm::length(v.position - centre), 0.5, 1e-12);
    EXPECT_NEAR(glm::dot(v.normal, (v.position - centre) / 0.5), 1, 1e-12);
  }
  for (std::size_t t = 0; t < r.triangles(); ++t) {
    const auto& a = r.vertices[r.indices[3 * t]];
    const auto& b = r.vertices[r.indices[3 * t + 1]];
    const auto& c = r.vertices[r.indices[3 * t + 2]];
    EXPECT_GT(glm::dot(glm::cross(b.position - a.position, c.position - a.position), a.normal + b.normal + c.normal), 0) << t;
  }
  EXPECT_EQ(r.vertices.back().uv, glm::dvec2(64, 16));
  EXPECT_EQ(s.meshes[3].triangles(), 18u);
  EXPECT_FALSE(s.meshes[3].vertex_colours);
  // peaks: MATLAB's peaks(0, 0) / 8 at the centre of its square.
  EXPECT_NEAR(host::plot_value(host::plot_function::peaks, 0, 0), (3 * std::exp(-1.0) - std::exp(-1.0) / 3) / 8, 1e-12);

  EXPECT_EQ(error_of(gv_minimal + "object t torus radius 1 tube 1 material m\n"), "bad.scene:5: a torus's tube (1) must be thinner than its radius (1)");
  EXPECT_EQ(error_of(gv_minimal + "object t torus sides 2 material m\n"), "bad.scene:5: sides must be an integer in 3..256, got 2");
  EXPECT_EQ(error_of(gv_minimal + "object t heightfield cells 257 material m\n"), "bad.scene:5: cells must be an integer in 1..256, got 257");
  EXPECT_EQ(error_of(gv_minimal + "object t heightfield function cos material m\n"), "bad.scene:5: unknown function 'cos' (sinc, peaks)");
  EXPECT_EQ(error_of(gv_minimal + "object t heightfield colormap hot material m\n"), "bad.scene:5: unknown colormap 'hot' (none, jet, viridis)");
  EXPECT_EQ(error_of(gv_minimal + "object t heightfield repeat 1 material m\n"), "bad.scene:5: 'object' expects a number for repeat, got 'material'");
  EXPECT_EQ(error_of(gv_minimal + "object t torus repeat -1 1 material m\n"), "bad.scene:5: repeat must be in 0..10000, got -1");
  EXPECT_EQ(error_of(gv_minimal + "object t torus texels_per_metre 3 material m\n"),
            "bad.scene:5: a torus's texture coordinates come from 'repeat', not texels_per_metre");
  EXPECT_EQ(error_of(gv_minimal + "object t box repeat 1 1 material m\n"), "bad.scene:5: unknown object option 'repeat'");
  // Terrain keeps its limit of 64 cells.
  EXPECT_EQ(error_of(gv_minimal + "object t terrain cells 65 material m\n"), "bad.scene:5: cells must be an integer in 1..64, got 65");
}

TEST(GvScene, TorusOnATerrainRestsOnIt) {
  // Lying flat, its lowest point is a tube's radius below its centre; tilted by 90 degrees, it
  // stands on its rim.
  const auto s = parse_scene(gv_minimal + "object land terrain size 50 cells 4 height 0 material m\n"
                             "object flat torus radius 2 tube 0.5 at 0 0 0 on land material m\n"
                             "object up torus radius 2 tube 0.5 tilt 90 at 10 0 0 on land material m\n",
                             "a.scene", ".");
  for (std::size_t k : {2u, 3u}) {
    double lowest = 1e9;
    for (const auto& v : s.meshes[k].vertices) lowest = std::min(lowest, v.position.y);
    EXPECT_NEAR(lowest, 0, 0.02) << k;  // the tube's polygons sit inside the exact surface
  }
}

TEST(GvScene, BuiltinPlotCounts) {
  const auto s = host::builtin_gv_plot();
  EXPECT_EQ(s.pipeline, host::pipeline_kind::gv);
  EXPECT_EQ(s.frames, 60);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[0].name, "surface");
  EXPECT_GE(s.meshes[0].triangles(), 10000u);
  EXPECT_LE(s.meshes[0].triangles(), 20000u);
  EXPECT_EQ(s.meshes[0].triangles(), 16200u);
  EXPECT_EQ(s.meshes[1].triangles(), 2304u);
  EXPECT_EQ(s.triangles(), 18504u);
  EXPECT_EQ(s.lights.size(), 1u);
  for (const auto& m : s.materials) EXPECT_GE(m.texture, 0) << m.name;
  for (const auto& t : s.textures) EXPECT_EQ(t.rgba.size(), 4u * static_cast<std::size_t>(t.width * t.height)) << t.name;
}

// The host's rounding (round_clamp, for every quantised vertex value) is std::nearbyint's,
// ties to even, inline: the same double for ties, values next to them, both sides of 2^52,
// signed zeros, NaN and the infinities, and random doubles of every size.
TEST(Quantise, RoundToNearestIsNearbyint) {
  auto same = [](double v) {
    const double want = std::nearbyint(v), got = host::round_to_nearest(v);
    if (std::isnan(want)) return std::isnan(got);
    return want == got && std::signbit(want) == std::signbit(got);
  };
  std::vector<double> special = {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0x1p52, -0x1p52, 0x1p52 - 0.5, -(0x1p52 - 0.5),
                                 0x1p51 + 0.5, -(0x1p51 + 0.5), 0x1p53, 1e300, -1e300, std::numeric_limits<double>::denorm_min(),
                                 std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN()};
  for (long long k = -3000; k <= 3000; ++k) {
    for (const double d : {0.5, 0.25, 0.75}) special.push_back(static_cast<double>(k) + d);
  }
  for (const double v : special) {
    EXPECT_TRUE(same(v)) << v;
    EXPECT_TRUE(same(std::nextafter(v, 0.0))) << v;
    EXPECT_TRUE(same(std::nextafter(v, 1e308))) << v;
    EXPECT_TRUE(same(std::nextafter(v, -1e308))) << v;
  }
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000000; ++i) {
    std::uint64_t bits = rng();
    if (i % 2) bits = (bits & 0x800fffffffffffffull) | (static_cast<std::uint64_t>(1000 + i % 80) << 52);  // |v| from 2^-23 to 2^56
    double v;
    std::memcpy(&v, &bits, sizeof v);
    ASSERT_TRUE(same(v)) << v;
  }
  EXPECT_EQ(host::round_clamp(-0.4, 0, 10), 0);
  EXPECT_EQ(host::round_clamp(std::nan(""), -5, 10), -5);
  EXPECT_EQ(host::round_clamp(10.5, 0, 10), 10);
  EXPECT_EQ(host::round_clamp(9.5, 0, 10), 10);
  EXPECT_EQ(host::round_clamp(8.5, 0, 10), 8);
}
