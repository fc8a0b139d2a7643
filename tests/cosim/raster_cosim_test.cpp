// The rasteriser in every view on the benchmark fly-by: the untimed C-sim, the cycle model,
// the netlist interpreter and the Verilated RTL produce the same frame bit for bit, in both
// partitions and with both setup variants; and all outputs agree every cycle in lockstep.
#include <gtest/gtest.h>

#include "Vraster_ir_adapter.hpp"
#include "Vraster_ir_serial_adapter.hpp"
#include "host/to_fixed.hpp"
#include "raster/tops.hpp"
#include "tb/cosim.hpp"
#include "tb/raster_run.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor;
using ir = raster::ir_config;

struct frame_case {
  raster::frame_job<ir> job;
  std::vector<std::uint16_t> expected;
  raster::raster_counts counts;
};

frame_case scene_frame(int frame) {
  static const auto scene = host::builtin_ir_flyby();
  static const auto textures = host::place_textures(scene);
  frame_case c;
  host::quantise_stats q;
  c.job = host::to_fixed(scene, host::project_frame(scene, frame), textures, q);
  raster::csim<ir> sim;
  c.counts = sim.render(c.job, c.expected);
  return c;
}

int differing(const std::vector<std::uint16_t>& a, const std::vector<std::uint16_t>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

template <bool Serial, class Adapter>
void expect_views_match(int frame, tb::partition p, bool with_netlist) {
  const auto c = scene_frame(frame);
  const auto design = raster::trace_raster_top<ir, Serial>();
  const auto ports = tb::port_names::of(design);
  const auto image = tb::prepare(c.job, p);
  const int reset = tb::reset_to_fill_pipelines(design);
  tb::value_view cycle_model(raster::make_raster_top_model<ir, Serial>());
  const auto model = tb::run_frame(cycle_model, ports, image, reset);
  ASSERT_TRUE(model.finished);
  EXPECT_EQ(differing(model.frame, c.expected), 0) << "cycle model vs C-sim, frame " << frame;
  EXPECT_EQ(model.status.at("pixels"), 16384u);
  EXPECT_EQ(model.bank.violations, 0);
  tb::rtl_view<Adapter> rtl;
  const auto verilated = tb::run_frame(rtl, ports, image, reset);
  ASSERT_TRUE(verilated.finished);
  EXPECT_EQ(differing(verilated.frame, c.expected), 0) << "Verilated RTL vs C-sim, frame " << frame;
  EXPECT_EQ(verilated.cycles, model.cycles);
  EXPECT_EQ(verilated.status, model.status);
  if (with_netlist) {
    tb::netlist_view netlist(design);
    const auto interpreted = tb::run_frame(netlist, ports, image, reset);
    ASSERT_TRUE(interpreted.finished);
    EXPECT_EQ(differing(interpreted.frame, c.expected), 0) << "netlist vs C-sim, frame " << frame;
    EXPECT_EQ(interpreted.status, model.status);
  }
  std::printf("[ frame    ] %d (%s): %llu cycles in every view\n", frame, tb::partition_name(p),
              static_cast<unsigned long long>(model.cycles));
}

}  // namespace

TEST(RasterViews, AllHardwareParallelSetup) { expect_views_match<false, Vraster_ir_adapter>(0, tb::partition::all_hardware, true); }
TEST(RasterViews, FillOnlyParallelSetup) { expect_views_match<false, Vraster_ir_adapter>(30, tb::partition::fill_only, true); }
TEST(RasterViews, AllHardwareSerialSetup) { expect_views_match<true, Vraster_ir_serial_adapter>(45, tb::partition::all_hardware, false); }
TEST(RasterViews, FillOnlySerialSetup) { expect_views_match<true, Vraster_ir_serial_adapter>(59, tb::partition::fill_only, false); }

TEST(RasterViews, LockstepEveryCycle) {
  // All outputs of the three views compared every cycle over a whole frame, the board
  // model answering the cycle model's bank requests.
  const auto c = scene_frame(20);
  const auto image = tb::prepare(c.job, tb::partition::all_hardware);
  const auto design = raster::trace_raster_top<ir, false>();
  auto cosim = tb::design_cosim(design, &raster::make_raster_top_model<ir, false>);
  tb::add_rtl_view<Vraster_ir_adapter, tb::rtl_view>(cosim, design);
  const auto ports = tb::port_names::of(design);
  std::map<std::string, std::size_t> in, out;
  for (std::size_t i = 0; i < ports.inputs.size(); ++i) in[ports.inputs[i]] = i;
  for (std::size_t i = 0; i < ports.outputs.size(); ++i) out[ports.outputs[i]] = i;
  auto board = std::make_shared<tb::board>();
  for (const auto& blk : image.blocks) board->host_write(blk.bank, blk.addr, blk.words);
  board->give_all(tb::bank_owner::fpga);
  const int reset = tb::reset_to_fill_pipelines(design);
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
      for (const auto& [name, value] : image.control) inputs[in[name]] = value;
      inputs[in["control_start"]] = cycle == static_cast<std::uint64_t>(reset);
    }
    for (int k = 0; k < 4; ++k) inputs[in["bank_rdata_" + std::to_string(k)]] = board->read_data()[static_cast<std::size_t>(k)];
  };
  const auto result = cosim.run({.cycles = 14000, .reset_cycles = reset, .fst_on_mismatch = "raster_lockstep.fst"}, stim);
  EXPECT_TRUE(result.passed()) << result.report();
  board->give_all(tb::bank_owner::host);
  EXPECT_EQ(differing(tb::read_frame(*board), c.expected), 0);
  std::printf("[ cosim    ] %s\n", result.report().c_str());
}
