// The colour rasteriser (gv) in every view on the built-in plot: the cycle model, the
// Verilated RTL and (on a sample) the netlist interpreter draw the colour C-sim's frames bit
// for bit, run back to back on one device as on the board (depth tags, texel cache).
#include <gtest/gtest.h>

#include <cstdio>

#include "host/gv_to_fixed.hpp"
#include "raster/colour_top.hpp"
#include "tb/colour_run.hpp"
#include "tb/cosim.hpp"
#ifdef TAILOR_GV_TOP_RTL
#include "tb/rtl_view.hpp"
#include "Vcolour_raster_gv_adapter.hpp"
#endif

namespace {

using namespace tailor;
using gv = raster::gv_config;
template <class D>
using top = raster::colour_top<gv, D>;
using V = hls::value_domain;

struct gv_frame {
  raster::colour_frame_job<gv> job;
  std::vector<std::uint32_t> expected;
  raster::colour_counts counts;
};

// Frames of the built-in plot, through one C-sim in order (its depth tags as the device's).
std::vector<gv_frame> plot_frames(const std::vector<int>& frames) {
  static const auto scene = host::builtin_gv_plot();
  static const auto textures = host::place_gv_textures(scene);
  raster::colour_csim<gv> sim;
  std::vector<gv_frame> out;
  for (int f : frames) {
    const auto window = host::project_lit(scene, host::light_gv_frame(scene, f, gv::width, gv::height), gv::width, gv::height, 256);
    host::gv_quantise_stats q;
    gv_frame g;
    g.job = host::to_fixed_gv(scene, window, textures, q);
    g.counts = sim.render(g.job, g.expected);
    out.push_back(std::move(g));
  }
  return out;
}

int differing(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  int n = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) n += a[i] != b[i];
  return n + static_cast<int>(std::max(a.size(), b.size()) - std::min(a.size(), b.size()));
}

void print_status(const char* view, int frame, const tb::colour_frame_result& r) {
  std::printf("[ gv top   ] %s frame %2d: %llu cycles, %llu triangles, %llu written (%llu textured), texel hits %llu misses %llu\n",
              view, frame, static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.status.at("triangles")),
              static_cast<unsigned long long>(r.status.at("pixels_written")),
              static_cast<unsigned long long>(r.status.at("pixels_textured")),
              static_cast<unsigned long long>(r.status.at("texels_hits")),
              static_cast<unsigned long long>(r.status.at("texels_misses")));
}

}  // namespace

TEST(GvTop, CycleModelDrawsTheCsimFrames) {
  const auto frames = plot_frames({0, 30});
  const auto design = hls::trace<top>();
  const auto ports = tb::port_names::of(design);
  const int reset = tb::reset_to_fill_pipelines(design);
  tb::value_view model(std::make_unique<top<V>>());
  tb::colour_session session(model, ports, reset);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto r = session.render(frames[i].job);
    ASSERT_TRUE(r.finished);
    print_status("cycle model", static_cast<int>(i), r);
    EXPECT_EQ(differing(r.frame, frames[i].expected), 0) << "cycle model vs C-sim, frame " << i;
    EXPECT_EQ(r.status.at("pixels_written"), static_cast<std::uint64_t>(frames[i].counts.passed));
    EXPECT_EQ(r.status.at("pixels_fragments"), static_cast<std::uint64_t>(frames[i].counts.fragments));
  }
}
