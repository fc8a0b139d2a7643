// The scene format: every malformed input gets an error that names the file and the line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "host/geometry.hpp"
#include "host/scene.hpp"
#include "host/to_fixed.hpp"
#include "tb/raster_run.hpp"

namespace {

using tailor::host::parse_scene;
using tailor::host::scene_error;

const std::string minimal = "key 0 pos 0 5 -20 target 0 0 0\nmaterial m\nobject b box size 1 1 1 material m\n";

std::string error_of(const std::string& text) {
  try {
    parse_scene(text, "bad.scene", ".");
  } catch (const scene_error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(Scene, BuiltinParsesAndCounts) {
  const auto s = tailor::host::builtin_ir_flyby();
  EXPECT_EQ(s.frames, 60);
  EXPECT_GE(s.triangles(), 150u);
  EXPECT_LE(s.triangles(), 400u);
  EXPECT_EQ(s.heat.size(), 4u);
  EXPECT_EQ(s.path.size(), 4u);
}

TEST(Scene, ErrorsNameFileAndLine) {
  EXPECT_EQ(error_of("frobnicate 3\n"), "bad.scene:1: unknown keyword 'frobnicate'");
  EXPECT_EQ(error_of(minimal + "frames ten\n"), "bad.scene:4: 'frames' expects a number for frames, got 'ten'");
  EXPECT_EQ(error_of(minimal + "frames 0\n"), "bad.scene:4: frames must be an integer in 1..100000, got 0");
  EXPECT_EQ(error_of("key 0 pos 0 0 0\n"), "bad.scene:1: a key needs pos and target");
  EXPECT_EQ(error_of("key 0 pos 1 2\n"), "bad.scene:1: 'key' needs a position");
  EXPECT_EQ(error_of("key 0 pos 1 2 x target 0 0 0\n"), "bad.scene:1: 'key' expects a number for a position, got 'x'");
  EXPECT_EQ(error_of("key 0 pos 0 1 0 target 0 1 0\n"), "bad.scene:1: a key's target must differ from its position");
  EXPECT_EQ(error_of("key 5 pos 0 1 0 target 0 0 1\nkey 2 pos 0 1 0 target 0 0 1\n"),
            "bad.scene:2: keys must be in increasing frame order");
  EXPECT_EQ(error_of(minimal + "object c box size 1 1 1 material steel\n"), "bad.scene:4: unknown material 'steel'");
  EXPECT_EQ(error_of(minimal + "object c box size 1 1 1\n"), "bad.scene:4: object 'c' needs a material");
  EXPECT_EQ(error_of(minimal + "object c sphere material m\n"),
            "bad.scene:4: unknown primitive 'sphere' (box, cylinder, pyramid, terrain, heightfield, torus, obj)");
  EXPECT_EQ(error_of(minimal + "material m\n"), "bad.scene:4: material 'm' is defined twice");
  EXPECT_EQ(error_of(minimal + "material n emissivity 1.5\n"), "bad.scene:4: emissivity must be in 0..1, got 1.5");
  EXPECT_EQ(error_of(minimal + "texture t checker 30 32 4 0 255\n"), "bad.scene:4: texture sides must be powers of two");
  EXPECT_EQ(error_of(minimal + "material n texture nothing\n"), "bad.scene:4: unknown texture 'nothing'");
  EXPECT_EQ(error_of(minimal + "heat h radius 3\n"), "bad.scene:4: a heat source needs 'at x y z'");
  EXPECT_EQ(error_of(minimal + "object c box at 0 0 0 on hills material m\n"),
            "bad.scene:4: 'on hills': no terrain object of that name before this line");
  EXPECT_EQ(error_of(minimal + "camera fov 200\n"), "bad.scene:4: fov must be in 5..170, got 200");
  EXPECT_EQ(error_of(minimal + "camera near 10 far 5\n"), "bad.scene:4: camera far must be beyond near");
  // Found by fuzz_scene: a position of 5e306 on a terrain overflowed the noise lattice's int.
  EXPECT_EQ(error_of("key 0 pos 5e306 0 0 target 0 0 0\n"), "bad.scene:1: a position must be in -1000000..1000000, got 5e+306");
  EXPECT_EQ(error_of(minimal + "object c box size 1 1 -2e6 material m\n"), "bad.scene:4: a size must be in -1000000..1000000, got -2000000");
  EXPECT_EQ(error_of(minimal + "radiance sun 0 1e300 0\n"), "bad.scene:4: a sun direction must be in -1000000..1000000, got 1e+300");
  EXPECT_EQ(error_of("material m\n"), "bad.scene: the scene has no camera key");
  EXPECT_EQ(error_of("key 0 pos 0 5 -20 target 0 0 0\n"), "bad.scene: the scene has no object");
  EXPECT_EQ(error_of(minimal + "object o obj material m\n"), "bad.scene:4: an obj object needs 'file <name>'");
  const std::string obj = error_of(minimal + "object o obj file missing.obj material m\n");
  EXPECT_EQ(obj.rfind("bad.scene:4: cannot read OBJ mesh ./missing.obj", 0), 0u) << obj;
  const std::string png = error_of(minimal + "texture t file missing.png\n");
  EXPECT_EQ(png.rfind("bad.scene:4: cannot read texture image ./missing.png", 0), 0u) << png;
}

TEST(Scene, LoadsObjMeshesAndFiles) {
  const auto dir = std::filesystem::temp_directory_path() / "tailor_scene_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\nf 4 5 6\n";
  std::ofstream(dir / "s.scene") << "key 0 pos 0 0 -5 target 0 0 0\nmaterial m\nobject t obj file tri.obj material m\n";
  const auto s = tailor::host::load_scene((dir / "s.scene").string());
  EXPECT_EQ(s.triangles(), 1u);  // the degenerate face of the file is skipped, and counted
  EXPECT_EQ(s.degenerate_faces(), 1);
  EXPECT_THROW(tailor::host::load_scene((dir / "none.scene").string()), scene_error);
}

namespace {
// The error of a scene whose one object is an OBJ file with this text.
std::string obj_error(const std::string& obj) {
  const auto dir = std::filesystem::temp_directory_path() / "tailor_obj_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.obj", std::ios::binary) << obj;
  try {
    parse_scene(minimal + "object o obj file bad.obj material m\n", "bad.scene", dir.string());
  } catch (const scene_error& e) {
    const std::string prefix = "bad.scene:4: " + (dir / "bad.obj").string() + ":";
    const std::string m = e.what();
    return m.rfind(prefix, 0) == 0 ? m.substr(prefix.size()) : m;
  }
  return "(no error)";
}
}  // namespace

TEST(Scene, ObjFaceIndicesOutOfRangeNameTheObjLine) {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // Two vertices and `f 1 2 9` loaded as a triangle read from beyond the vertex array.
  EXPECT_EQ(obj_error("v 0 0 0\nv 1 0 0\nf 1 2 9\n"), "3: vertex index 9 is out of range: the file has 2 vertices");
  EXPECT_EQ(obj_error(tri + "vn 0 0 1\nf 1//1 2//1 3//2\n"), "5: normal index 2 is out of range: the file has 1 normals");
  EXPECT_EQ(obj_error(tri + "vt 0 0\n\n# a comment\nf 1/1 2/1 3/7\n"),
            "7: texture coordinate index 7 is out of range: the file has 1 texture coordinates");
  EXPECT_EQ(obj_error(tri + "vt 0 0\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/-2\n"),
            "6: normal index -2 is out of range: 1 normals come before this line");
  EXPECT_EQ(obj_error(tri + "f -1 -2 -4\n"), "4: vertex index -4 is out of range: 3 vertices come before this line");
  EXPECT_EQ(obj_error(tri + "f 1 2 3\nf 1 2 0\n"), "5: vertex index 0 is not allowed: OBJ indices start at 1 (or count back from -1)");
  EXPECT_EQ(obj_error(tri + "f 1 2 99999999999\n"), "4: vertex index 99999999999 is out of range: the file has 3 vertices");
  // A quad and a pentagon: tinyobjloader reads the vertices of polygons when it splits them.
  EXPECT_EQ(obj_error(tri + "f 1 2 3 4\n"), "4: vertex index 4 is out of range: the file has 3 vertices");
  EXPECT_EQ(obj_error(tri + "f 1 2 3 1 50\n"), "4: vertex index 50 is out of range: the file has 3 vertices");
  // The first bad line is named; \r\n and \r end lines too.
  EXPECT_EQ(obj_error(tri + "f 1 2 3\r\nf 1 2 5\rf 1 2 6\n"), "5: vertex index 5 is out of range: the file has 3 vertices");
  // Forward references are indices of the file, as tinyobjloader reads them.
  EXPECT_EQ(obj_error("f 1 2 3\n" + tri), "(no error)");
  EXPECT_EQ(obj_error(tri + "v 1e999 0 0\nf 1 2 4\n"), "4: vertex coordinate inf is not a finite number");
}

TEST(Scene, ObjDegenerateFacesAreCounted) {
  const auto dir = std::filesystem::temp_directory_path() / "tailor_obj_test";
  std::filesystem::create_directories(dir);
  // A good triangle; one of no area; two of two corners; a collinear quad (two triangles).
  std::ofstream(dir / "faces.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nv 3 0 0\n"
                                      "f 1 2 3\nf 1 2 4\nf 1 2\nf 3 1\nf 1 2 4 5\n";
  const auto s = parse_scene(minimal + "object o obj file faces.obj material m\n", "f.scene", dir.string());
  EXPECT_EQ(s.meshes.back().triangles(), 1u);
  EXPECT_EQ(s.meshes.back().degenerate_faces, 5);
  EXPECT_EQ(s.degenerate_faces(), 5);
}

// Found by fuzz_scene: the terrain's noise took lattice coordinates as int, and a point far
// out on a small terrain is beyond it (undefined; the sanitizer build aborts on it).
TEST(Scene, FarOutOnASmallTerrain) {
  const auto s = parse_scene(minimal + "object land terrain size 0.001 scale 0.000001 height 1 material m\n"
                                       "object far box at 1000000 0 -1000000 on land material m\n"
                                       "heat h at -1000000 0 1000000 on land\n",
                             "far.scene", ".");
  for (const auto& v : s.meshes.back().vertices) EXPECT_TRUE(std::isfinite(v.position.y));
  EXPECT_TRUE(std::isfinite(s.heat.back().position.y));
}

TEST(Geometry, CullsAndClipsAndCounts) {
  // One triangle in front, one facing away, one behind the camera, one degenerate, one
  // crossing the near plane, one far outside the guard band.
  const std::string text = R"(key 0 pos 0 0 -10 target 0 0 0
camera near 1 far 1000
material m
object a box size 2 2 2 at 0 0 0 material m
object behind box size 1 1 1 at 0 0 -30 material m
object huge box size 400 1 1 at 0 0 10 material m
object floor box size 20 0.2 20 at 0 -1 -5 material m
)";
  const auto s = parse_scene(text, "g.scene", ".");
  const auto g = tailor::host::project_frame(s, 0);
  EXPECT_EQ(g.stats.input, 48);  // four boxes
  EXPECT_GT(g.stats.back_facing, 0);
  EXPECT_GT(g.stats.off_screen, 0);
  EXPECT_GT(g.stats.near_clipped, 0);
  EXPECT_GT(g.stats.guard_clipped, 0);
  EXPECT_EQ(g.stats.output, static_cast<long long>(g.triangles.size()));
  EXPECT_GT(g.stats.output, 0);
  // Every input triangle is accounted for: culled, or passed on (clipping may split one).
  EXPECT_LE(g.stats.back_facing + g.stats.off_screen, g.stats.input);
  for (const auto& t : g.triangles) {
    for (const auto& v : t.v) {
      EXPECT_GE(v.x, -128 - 1e-6);
      EXPECT_LE(v.x, 128 + 127 + 1e-6);
      EXPECT_GT(v.q, 0);
      EXPECT_LE(v.q, 1.0 + 1e-9);
    }
    EXPECT_GT(tailor::host::twice_area(t.v[0], t.v[1], t.v[2]), 0);
  }
}

TEST(Geometry, TrianglesBeyondTheIdsAreDroppedAndCounted) {
  // A 64x64-cell terrain seen from above: 8192 triangles, far more than 1023 ids.
  const std::string text = R"(key 0 pos 0 40 -1 target 0 0 0
camera fov 120
material m
object land terrain size 60 cells 64 height 0 material m
)";
  const auto s = parse_scene(text, "many.scene", ".");
  const auto g = tailor::host::project_frame(s, 0);
  EXPECT_EQ(g.triangles.size(), static_cast<std::size_t>(tailor::raster::ir_config::max_triangles));
  EXPECT_GT(g.stats.over_limit, 0);
  // The job that reaches the board fits the configuration's triangle count.
  tailor::host::quantise_stats q;
  const auto job = tailor::host::to_fixed(s, g, tailor::host::place_textures(s), q);
  EXPECT_NO_THROW(tailor::tb::prepare(job, tailor::tb::partition::all_hardware));
}
