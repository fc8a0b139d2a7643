// The colour rasteriser (gv, and gv32 on a sample) in every view on the built-in plot: the
// cycle model, the Verilated RTL and (on a sample) the netlist interpreter draw the colour
// C-sim's frames bit for bit, run back to back on one device as on the board (depth tags,
// texel cache).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "host/gv_to_fixed.hpp"
#include "raster/tops.hpp"
#include "tb/colour_run.hpp"
#include "tb/cosim.hpp"
#ifdef TAILOR_GV_TOP_RTL
#include "tb/rtl_view.hpp"
#include "Vcolour_raster_gv32_adapter.hpp"
#include "Vcolour_raster_gv_adapter.hpp"
#endif

namespace {

using namespace tailor;
using gv = raster::gv_config;
using gv32 = raster::gv32_config;
using V = hls::value_domain;

template <class C = gv>
struct gv_frame {
  raster::colour_frame_job<C> job;
  std::vector<std::uint32_t> expected;
  raster::colour_counts counts;
};

// Frames of the built-in plot, through one C-sim in order (its depth tags as the device's).
template <class C = gv>
std::vector<gv_frame<C>> plot_frames(const std::vector<int>& frames) {
  static const auto scene = host::builtin_gv_plot();
  static const auto textures = host::place_gv_textures<C>(scene);
  raster::colour_csim<C> sim;
  std::vector<gv_frame<C>> out;
  for (int f : frames) {
    const auto window = host::project_lit(scene, host::light_gv_frame(scene, f, C::width, C::height), C::width, C::height, 256);
    host::gv_quantise_stats q;
    gv_frame<C> g;
    g.job = host::to_fixed_gv<C>(scene, window, textures, q);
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

template <class Frames, class Session>
void expect_csim_frames(const char* view, const Frames& frames, Session& session) {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto r = session.render(frames[i].job);
    ASSERT_TRUE(r.finished);
    std::printf("[ gv32 top ] %s frame %zu: %llu cycles, %llu written, depth accesses %llu\n", view, i,
                static_cast<unsigned long long>(r.cycles), static_cast<unsigned long long>(r.status.at("pixels_written")),
                static_cast<unsigned long long>(r.status.at("depth_accesses")));
    EXPECT_EQ(differing(r.frame, frames[i].expected), 0) << view << " vs C-sim, frame " << i;
    EXPECT_EQ(r.status.at("pixels_written"), static_cast<std::uint64_t>(frames[i].counts.passed));
    EXPECT_EQ(r.status.at("pixels_fragments"), static_cast<std::uint64_t>(frames[i].counts.fragments));
  }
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
  const auto frames = plot_frames({0, 30, 31, 50});
  const auto design = raster::trace_colour_top<gv>();
  const auto ports = tb::port_names::of(design);
  const int reset = tb::reset_to_fill_pipelines(design);
  tb::value_view model(raster::make_colour_top_model<gv>());
  tb::colour_session session(model, ports, reset);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto r = session.render(frames[i].job);
    ASSERT_TRUE(r.finished);
    print_status("cycle model", static_cast<int>(i), r);
    if (std::getenv("GV_STATUS")) for (const auto& [k, v] : r.status) std::printf("    %s = %llu\n", k.c_str(), static_cast<unsigned long long>(v));
    EXPECT_EQ(differing(r.frame, frames[i].expected), 0) << "cycle model vs C-sim, frame " << i;
    EXPECT_EQ(r.status.at("pixels_written"), static_cast<std::uint64_t>(frames[i].counts.passed));
    EXPECT_EQ(r.status.at("pixels_fragments"), static_cast<std::uint64_t>(frames[i].counts.fragments));
  }
}

// gv32 (RGBA8888, 24-bit depth, one pixel a word): the same source at other widths, two
// frames in a row from reset.
TEST(Gv32Top, CycleModelDrawsTheCsimFrames) {
  const auto frames = plot_frames<gv32>({0, 31});
  const auto design = raster::trace_colour_top<gv32>();
  tb::value_view model(raster::make_colour_top_model<gv32>());
  tb::colour_session_gv32 session(model, tb::port_names::of(design), tb::reset_to_fill_pipelines(design));
  expect_csim_frames("cycle model", frames, session);
}

#ifdef TAILOR_GV_TOP_RTL
TEST(Gv32Top, VerilatedRtlDrawsTheCsimFrames) {
  const auto frames = plot_frames<gv32>({0, 31});
  const auto design = raster::trace_colour_top<gv32>();
  tb::rtl_view<Vcolour_raster_gv32_adapter> rtl;
  tb::colour_session_gv32 session(rtl, tb::port_names::of(design), tb::reset_to_fill_pipelines(design));
  expect_csim_frames("Verilated RTL", frames, session);
}

TEST(GvTop, VerilatedRtlDrawsTheCsimFrames) {
  // From reset (the full colour clear and the depth buffer's first clear), then two
  // frames in a row (the resolve of the words the first wrote and the second does not).
  const auto frames = plot_frames({0, 30, 31});
  const auto design = raster::trace_colour_top<gv>();
  const auto ports = tb::port_names::of(design);
  const int reset = tb::reset_to_fill_pipelines(design);
  tb::value_view model(raster::make_colour_top_model<gv>());
  tb::rtl_view<Vcolour_raster_gv_adapter> rtl;
  tb::colour_session model_session(model, ports, reset), rtl_session(rtl, ports, reset);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const auto m = model_session.render(frames[i].job);
    const auto r = rtl_session.render(frames[i].job);
    ASSERT_TRUE(r.finished);
    print_status("Verilated RTL", static_cast<int>(i), r);
    EXPECT_EQ(differing(r.frame, frames[i].expected), 0) << "Verilated RTL vs C-sim, frame " << i;
    EXPECT_EQ(r.cycles, m.cycles) << "frame " << i;
    EXPECT_EQ(r.status, m.status) << "frame " << i;
  }
}

TEST(GvTop, LockstepEveryCycle) {
  // Every output of the three views (the netlist interpreter among them) compared every
  // cycle over a whole frame from reset, the board model answering the cycle model's bank
  // requests; the frame left in the colour bank is the C-sim's.
  const auto frames = plot_frames({59});
  const auto design = raster::trace_colour_top<gv>();
  const int reset = tb::reset_to_fill_pipelines(design);
  tb::value_view model(raster::make_colour_top_model<gv>());
  tb::colour_session session(model, tb::port_names::of(design), reset);
  const auto cycles = session.render(frames[0].job).cycles + 1;
  auto cosim = tb::design_cosim(design, &raster::make_colour_top_model<gv>);
  tb::add_rtl_view<Vcolour_raster_gv_adapter, tb::rtl_view>(cosim, design);
  const auto ports = tb::port_names::of(design);
  std::map<std::string, std::size_t> in, out;
  for (std::size_t i = 0; i < ports.inputs.size(); ++i) in[ports.inputs[i]] = i;
  for (std::size_t i = 0; i < ports.outputs.size(); ++i) out[ports.outputs[i]] = i;
  // The host's side of the frame, as colour_session writes it.
  auto board = std::make_shared<tb::board>();
  tb::colour_session::write_commands(*board, frames[0].job);
  board->host_write(gv::spec.banks.texture, 0, frames[0].job.texture_words);
  board->give_all(tb::bank_owner::fpga);
  const auto control = tb::colour_session::control_of(frames[0].job);
  tb::stimulus stim = [&, board](std::uint64_t cycle, std::vector<hls::u128>& inputs, const std::vector<hls::u128>& previous) {
    std::array<tb::bank_access, 4> requests;
    for (int k = 0; k < 4; ++k) {
      const std::string p = "bank_" + std::to_string(k) + "_";
      auto& r = requests[static_cast<std::size_t>(k)];
      r.addr = static_cast<std::uint32_t>(previous[out[p + "addr"]]);
      r.wdata = static_cast<std::uint32_t>(previous[out[p + "wdata"]]);
      r.byte_enable = static_cast<std::uint32_t>(previous[out[p + "byte_enable"]]);
      r.write = previous[out[p + "write"]] != 0;
      r.read = previous[out[p + "read"]] != 0;
    }
    if (cycle > static_cast<std::uint64_t>(reset)) board->fpga_cycle(requests);
    std::fill(inputs.begin(), inputs.end(), 0);
    if (cycle >= static_cast<std::uint64_t>(reset)) {
      for (const auto& [name, value] : control) inputs[in[name]] = value;
      inputs[in["control_start"]] = cycle == static_cast<std::uint64_t>(reset);
    }
    for (int k = 0; k < 4; ++k) inputs[in["bank_rdata_" + std::to_string(k)]] = board->read_data()[static_cast<std::size_t>(k)];
  };
  const auto result = cosim.run({.cycles = cycles, .reset_cycles = reset, .fst_on_mismatch = "gv_lockstep.fst"}, stim);
  EXPECT_TRUE(result.passed()) << result.report();
  board->give_all(tb::bank_owner::host);
  const auto frame = board->host_read(gv::spec.banks.frame, 0, static_cast<std::uint32_t>(raster::colour_words<gv>));
  EXPECT_EQ(differing(frame, frames[0].expected), 0) << "lockstep frame vs C-sim";
  std::printf("[ cosim    ] %s\n", result.report().c_str());
}
#endif
