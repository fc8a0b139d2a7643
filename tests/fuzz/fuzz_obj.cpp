// Fuzz target: OBJ meshes (host::load_obj through tinyobjloader), and a frame of a scene made
// of the mesh that loads: projected and quantised for setup.
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "host/geometry.hpp"
#include "host/primitives.hpp"
#include "host/to_fixed.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tailor;

const fs::path& obj_path() {
  static const fs::path p = [] {
    const fs::path d = fs::temp_directory_path() / ("tailor_fuzz_obj_" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d / "input.obj";
  }();
  // Registered after p is made, so it runs before p is destroyed.
  static const bool cleanup = std::atexit([] {
    std::error_code ignored;
    fs::remove_all(obj_path().parent_path(), ignored);
  }) == 0;
  (void)cleanup;
  return p;
}

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

std::vector<std::string> tailor::fuzz::builtin_seeds() { return {}; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::ofstream(obj_path(), std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  host::placement place;
  place.rotate_degrees = 30;
  host::mesh m;
  try {
    m = host::load_obj(obj_path().string(), place, "fuzz.scene:1");
  } catch (const host::scene_error& e) {
    // load_obj's own scan of the file and tinyobjloader must agree on every statement.
    if (std::string(e.what()).find(": tinyobjloader ") != std::string::npos) fuzz::fail(e.what());
    fuzz::note("rejected with a scene_error");
    return 0;
  }
  fuzz::note("loaded");
  if (m.degenerate_faces > 0) fuzz::note("loaded, with degenerate faces counted");
  if (m.indices.empty() || m.indices.size() % 3 != 0) fuzz::fail("a mesh loaded without whole triangles");
  for (const auto i : m.indices)
    if (i >= m.vertices.size()) fuzz::fail("an index beyond the mesh's vertices");
  for (const auto& v : m.vertices) {
    if (!finite(v.position) || !std::isfinite(v.uv.x) || !std::isfinite(v.uv.y)) fuzz::fail("a vertex that is not finite");
    if (!finite(v.normal) || std::abs(glm::length(v.normal) - 1) > 1e-6) fuzz::fail("a normal that is not a unit vector");
  }
  // The mesh in front of a camera, as tailor-ir would render it.
  host::scene s;
  s.path.push_back({0, {0.5, 0.5, -4}, {0.5, 0.5, 0}});
  s.materials.push_back({});
  m.name = "input";
  s.meshes.push_back(std::move(m));
  const auto g = host::project_frame(s, 0);
  host::quantise_stats q;
  host::to_fixed(s, g, host::place_textures(s), q);
  fuzz::note("projected");
  return 0;
}
