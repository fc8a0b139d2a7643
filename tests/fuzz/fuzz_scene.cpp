// Fuzz target: the scene text format (host/scene.cpp, docs/scene.md), and what follows for a
// scene that parses: an ir scene's first and last frames projected, quantised for setup,
// rendered by the C-sim and laid out for the board in both partitions (what tailor-ir does);
// a gv scene's first and last frames rendered by the gv reference, small.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "host/geometry.hpp"
#include "host/scene.hpp"
#include "host/to_fixed.hpp"
#include "raster/csim.hpp"
#include "reference/gv_reference.hpp"
#include "tb/raster_run.hpp"
#include "tests/fuzz/fuzz.hpp"

namespace {

namespace fs = std::filesystem;
using namespace tailor;

// The folder the scenes' file names resolve in: an OBJ mesh and nothing else (inputs that
// name a path are skipped, so no other file is opened).
const std::string& base_dir() {
  static const std::string dir = [] {
    const fs::path d = fs::temp_directory_path() / ("tailor_fuzz_scene_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "mesh.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 -1\n"
                                     "f 1/1/1 3/3/1 2/2/1\nf 2 3 4\nf 1 2 2\n";
    return d.string();
  }();
  // Registered after dir is made, so it runs before dir is destroyed.
  static const bool cleanup = std::atexit([] {
    std::error_code ignored;
    fs::remove_all(base_dir(), ignored);
  }) == 0;
  (void)cleanup;
  return dir;
}

void frame(const host::scene& s, int f, const host::texture_placement& textures) {
  const auto g = host::project_frame(s, f);
  host::quantise_stats q;
  const auto job = host::to_fixed(s, g, textures, q);
  raster::csim<raster::ir_config> sim;
  std::vector<std::uint16_t> pixels;
  const auto counts = sim.render(job, pixels);
  if (pixels.size() != static_cast<std::size_t>(raster::ir_config::width * raster::ir_config::height)) {
    fuzz::fail("the C-sim's frame has " + std::to_string(pixels.size()) + " pixels");
  }
  if (counts.triangles > raster::ir_config::max_triangles) fuzz::fail("more triangles than ids reached setup");
  tb::prepare(job, tb::partition::all_hardware);
  tb::prepare(job, tb::partition::fill_only);
}

// Small frames: the reference's cost is per pixel as much as per triangle.
void gv_frame(const host::scene& s, int f) {
  const auto r = reference::render_gv(s, f, 64, 48);
  if (r.image.pixels.size() != 64u * 48 * 3) fuzz::fail("the gv reference's frame has " + std::to_string(r.image.pixels.size()) + " bytes");
  if (r.stats.covered > 64 * 48 || r.stats.written > r.stats.fragments || r.stats.input != static_cast<long long>(s.triangles())) {
    fuzz::fail("the gv reference's counts disagree");
  }
}

}  // namespace

std::vector<std::string> tailor::fuzz::builtin_seeds() { return {host::builtin_ir_flyby_text(), host::builtin_gv_plot_text()}; }

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  // Outside comments (which run from '#' to the end of the line, as the parser reads them).
  bool path = false, comment = false;
  for (const char c : text) {
    if (c == '\n') comment = false;
    else if (c == '#') comment = true;
    else if (c == '/' && !comment) path = true;
  }
  if (path) {
    fuzz::note("skipped: names a path");
    return 0;
  }
  host::scene s;
  try {
    s = host::parse_scene(text, "fuzz.scene", base_dir());
  } catch (const host::scene_error&) {
    fuzz::note("rejected with a scene_error");
    return 0;
  }
  fuzz::note("parsed");
  if (s.path.empty() || s.meshes.empty() || s.frames < 1) fuzz::fail("a scene without keys, objects or frames parsed");
  for (const auto& m : s.meshes) {
    if (m.indices.size() % 3 != 0) fuzz::fail("mesh " + m.name + ": indices are not whole triangles");
    for (const auto i : m.indices)
      if (i >= m.vertices.size()) fuzz::fail("mesh " + m.name + ": an index beyond its vertices");
  }
  if (s.pipeline == host::pipeline_kind::gv) {
    for (const auto& t : s.textures) {
      if (t.rgba.size() != 4 * static_cast<std::size_t>(t.width) * static_cast<std::size_t>(t.height)) fuzz::fail("texture " + t.name + ": not width x height RGBA texels");
    }
    gv_frame(s, 0);
    if (s.frames > 1) gv_frame(s, s.frames - 1);
    fuzz::note("rendered (gv)");
    return 0;
  }
  const auto textures = host::place_textures(s);
  frame(s, 0, textures);
  if (s.frames > 1) frame(s, s.frames - 1, textures);
  fuzz::note("rendered");
  return 0;
}
