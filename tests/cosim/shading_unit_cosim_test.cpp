// A configuration with a shading unit of its own in every view, built once for each tailor_shading_unit()
// (cmake/TailorShadingUnit.cmake names the configuration, its header and its Verilated models).
//
// The unit alone: every count once and random streams, in the cycle model, the netlist and the
// Verilated RTL, the pixels those of the function the C-sim calls. The fill with the unit: random
// stimulus in the cycle model and the netlist. A frame of the fly-by: the C-sim's frame is the
// infrared C-sim's counts through the unit, and the top's cycle model, netlist and Verilated RTL
// write it bit for bit, in the infrared top's cycles plus the unit's stages. The frame is written
// as a PNG beside this test, to be looked at.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include TAILOR_SHADING_UNIT_ADAPTER_HEADER
#include TAILOR_SHADED_TOP_ADAPTER_HEADER
#include TAILOR_SHADING_UNIT_HEADER
#include "host/image.hpp"
#include "host/to_fixed.hpp"
#include "raster/register_shading_unit.hpp"
#include "raster/same_records.hpp"
#include "raster/tops.hpp"
#include "tb/cosim.hpp"
#include "tb/frame_tap.hpp"
#include "tb/raster_run.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor;
using C = TAILOR_SHADING_UNIT_CONFIG;
using S = typename C::shader;
using P = typename C::pixel_format;
using ir = raster::ir_config;
using V = hls::value_domain;
static_assert(raster::same_records<C, ir> && C::width == ir::width && C::height == ir::height && C::lanes == ir::lanes,
              "tailor_shading_unit: the configuration is the infrared one with a shading unit of its own");

template <class D>
using unit = raster::shading_unit_block<S, D>;
template <class D>
using fill = raster::span_filler<C, D>;
template <class D>
using top = raster::raster_top<C, false, D>;

using counts = hls::uint<S::count_bits, V>;
constexpr int count_values = 1 << S::count_bits;

// A pixel's leaves as the output ports of a stream `name` show them.
std::vector<std::pair<std::string, hls::u128>> leaves_of(const std::string& name, const raster::pixel<P, V>& p) {
  std::vector<std::pair<std::string, hls::u128>> out;
  auto copy = p;
  hls::for_each_leaf(copy, [&](auto& leaf, const std::string& suffix, const std::string&) {
    out.emplace_back(name + "_data" + suffix, leaf.to_bits());
  });
  return out;
}

// A frame of the C-sim as an 8-bit RGB image.
host::rgb_image image_of(const std::vector<std::uint16_t>& frame) {
  host::rgb_image img{C::width, C::height, std::vector<std::uint8_t>(3 * frame.size())};
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const auto px = raster::unpack_word<P>(static_cast<std::uint32_t>(frame[i]))[0];
    const std::array<std::uint64_t, 3> channel{px.r.to_uint64(), px.g.to_uint64(), px.b.to_uint64()};
    for (std::size_t c = 0; c < 3; ++c) {
      const double top = std::ldexp(1.0, P::channel_bits[c]) - 1;
      img.pixels[3 * i + c] = static_cast<std::uint8_t>(std::lround(static_cast<double>(channel[c]) * 255 / top));
    }
  }
  return img;
}

}  // namespace

TEST(ShadingUnit, EveryCountInThreeViews) {
  // Every count once, in order, with bubbles on both sides; each pixel that leaves the cycle
  // model is checked against the C-sim's function, and the other views against the cycle model.
  const auto cosim = tb::block_cosim<unit>().with_rtl<TAILOR_SHADING_UNIT_ADAPTER, tb::rtl_view>();
  const tb::cosim_options options{.cycles = 3 * count_values};
  const auto reset = static_cast<std::uint64_t>(cosim.harness().reset_cycles(options));
  const auto valid = cosim.input("counts_valid"), data = cosim.input("counts_data"), ready = cosim.input("pixel_ready");
  const auto taken = cosim.output("counts_ready"), out_valid = cosim.output("pixel_valid");
  struct progress {
    int offered = 0, received = 0, wrong = 0;
  };
  auto state = std::make_shared<progress>();
  std::mt19937 rng(5);
  tb::stimulus stim = [&, state](std::uint64_t cycle, std::vector<hls::u128>& in, const std::vector<hls::u128>& previous) mutable {
    if (cycle > reset) {
      if (in[valid] && previous[taken]) ++state->offered;
      if (in[ready] && previous[out_valid] && state->received < count_values) {
        for (const auto& [port, bits] : leaves_of("pixel", S::pixel_of(counts(state->received), [] {}))) {
          if (previous[cosim.output(port)] != bits) ++state->wrong;
        }
        ++state->received;
      }
    }
    in[valid] = cycle >= reset && state->offered < count_values && rng() % 5 != 0;
    in[data] = static_cast<hls::u128>(state->offered % count_values);
    in[ready] = rng() % 5 != 0;
  };
  const auto result = cosim.run(options, stim);
  EXPECT_TRUE(result.passed()) << result.report();
  EXPECT_EQ(state->received, count_values);
  EXPECT_EQ(state->wrong, 0) << "pixels of the cycle model unlike the C-sim's function's";
  std::printf("[ cosim    ] every count: %s\n", result.report().c_str());
}

TEST(ShadingUnit, RandomStreamsInThreeViews) {
  const auto cosim = tb::block_cosim<unit>().with_rtl<TAILOR_SHADING_UNIT_ADAPTER, tb::rtl_view>();
  const auto result = cosim.run({.cycles = 20000}, std::nullopt, {.seed = 3, .valid_probability = 0.6, .ready_probability = 0.6});
  EXPECT_TRUE(result.passed()) << result.report();
  std::printf("[ cosim    ] %s\n", result.report().c_str());
}

TEST(ShadedFill, RandomInCycleModelAndNetlist) {
  // The fill's RTL runs inside the top's below.
  const auto result = tb::block_cosim<fill>().run({.cycles = 20000}, std::nullopt, {.seed = 3, .valid_probability = 0.6});
  EXPECT_TRUE(result.passed()) << result.report();
  EXPECT_EQ(result.views, 2u);
}

TEST(ShadedFrame, FlybyInEveryView) {
  constexpr int frame = 36;  // heat sources in view
  const auto scene = host::builtin_ir_flyby();
  host::quantise_stats q;
  const auto ir_job = host::to_fixed(scene, host::project_frame(scene, frame), host::place_textures(scene), q);
  const auto job = raster::job_as<C>(ir_job);

  // The C-sim: the infrared C-sim's counts, each through the unit.
  std::vector<std::uint16_t> expected, heat;
  raster::csim<C> sim;
  raster::csim<ir> grey;
  EXPECT_EQ(sim.render(job, expected), grey.render(ir_job, heat));
  int unlike = 0;
  for (std::size_t i = 0; i < heat.size(); ++i) unlike += expected[i] != raster::shaded_slot<S>(counts(heat[i]));
  EXPECT_EQ(unlike, 0) << "C-sim pixels that are not the infrared counts through the unit";
  if constexpr (P::kind != raster::pixel_kind::grey) {
    const std::string png = std::string(TAILOR_BINARY_DIR) + "/" + TAILOR_SHADING_UNIT_NAME + "_flyby_" + std::to_string(frame) + ".png";
    host::write_png_rgb(png, image_of(expected));
    std::printf("[ frame    ] %s\n", png.c_str());
  }

  // The top in three views, from the infrared command lists (the same records).
  const auto image = tb::prepare(ir_job, tb::partition::all_hardware);
  const auto design = hls::trace<top>();
  const auto ports = tb::port_names::of(design);
  const int reset = tb::reset_to_fill_pipelines(design);
  const auto ir_design = raster::trace_raster_top<ir, false>();
  tb::value_view ir_model(raster::make_raster_top_model<ir, false>());
  const auto ir_run = tb::run_frame(ir_model, tb::port_names::of(ir_design), image, tb::reset_to_fill_pipelines(ir_design));
  ASSERT_TRUE(ir_run.finished);

  auto run = [&](tb::view& device) {
    tb::frame_tap<C> tap(device, ports.outputs);
    const auto r = tb::run_frame(tap, ports, image, reset);
    EXPECT_TRUE(r.finished) << device.name();
    int differ = 0;
    const auto written = tap.frame();
    for (std::size_t i = 0; i < expected.size(); ++i) differ += written[i] != expected[i];
    EXPECT_EQ(differ, 0) << device.name() << " vs C-sim";
    EXPECT_EQ(tap.counters().violations + tap.counters().out_of_range, 0) << device.name();
    EXPECT_EQ(r.cycles, ir_run.cycles + S::stages) << device.name() << ": the infrared top's cycles and the unit's latency";
    for (const char* count : {"triangles", "spans", "spans_dropped", "visible_spans", "pixels", "textured_pixels", "db_peak"}) {
      EXPECT_EQ(r.status.at(count), ir_run.status.at(count)) << device.name() << ": " << count;
    }
    return r;
  };
  tb::value_view cycle_model(std::make_unique<top<V>>());
  tb::netlist_view netlist(design);
  tb::rtl_view<TAILOR_SHADED_TOP_ADAPTER> rtl;
  const auto model = run(cycle_model);
  EXPECT_EQ(run(netlist).status, model.status);
  EXPECT_EQ(run(rtl).status, model.status);
  std::printf("[ frame    ] %d: %llu cycles in every view (the infrared top's %llu)\n", frame,
              static_cast<unsigned long long>(model.cycles), static_cast<unsigned long long>(ir_run.cycles));
}
