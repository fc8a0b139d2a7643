// Every rasteriser block in three views (cycle model, netlist, Verilated RTL): random
// stimulus with back-pressure, and scene-driven streams from a frame of the fly-by.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "Vfifo_d4_adapter.hpp"
#include "Vserial_fill_ir_adapter.hpp"
#include "Vsetup_parallel_ir_adapter.hpp"
#include "Vsetup_serial_ir_adapter.hpp"
#include "Vspan_filler_ir_adapter.hpp"
#include "Vspan_inserter_ir_adapter.hpp"
#include "Vspan_walker_ir_adapter.hpp"
#include "host/fill_commands.hpp"
#include "host/to_fixed.hpp"
#include "raster/serial_fill_unit.hpp"
#include "raster/csim.hpp"
#include "raster/top.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace {

using namespace tailor;
using C = raster::ir_config;
using V = hls::value_domain;
using tb::block_cosim;
using tb::rtl_view;

template <class D>
using setup_p = raster::setup_parallel<C, D>;
template <class D>
using setup_s = raster::setup_serial<C, D>;
template <class D>
using walker = raster::span_walker<C, D>;
template <class D>
using inserter = raster::span_inserter<C, D>;
template <class D>
using filler = raster::span_filler<C, D>;
template <class D>
using serial = raster::serial_fill<C, D>;
template <class D>
using span_fifo = hls::reg_fifo<raster::span<C, D>, 4, D>;

template <class Cosim>
void expect_pass(const Cosim& c, std::uint64_t cycles, std::optional<tb::stimulus> s = std::nullopt) {
  const auto r = c.run({.cycles = cycles}, s, {.seed = 3, .valid_probability = 0.6, .ready_probability = 0.6});
  EXPECT_TRUE(r.passed()) << r.report();
  std::printf("[ cosim    ] %s\n", r.report().c_str());
}

// Presents a list of items on a valid/ready input stream, in order, each until taken.
template <class T>
struct feeder {
  std::string port;
  std::vector<T> items;
  std::size_t next = 0;
  bool offered = false;
  void drive(const std::map<std::string, std::size_t>& in, const std::map<std::string, std::size_t>& out,
             std::vector<hls::u128>& inputs, const std::vector<hls::u128>& previous, bool offer_now) {
    if (offered && previous[out.at(port + "_ready")]) ++next;
    offered = offer_now && next < items.size();
    inputs[in.at(port + "_valid")] = offered;
    if (next < items.size()) {
      auto copy = items[next];
      hls::for_each_leaf(copy, [&](auto& leaf, const std::string& suffix, const std::string&) {
        inputs[in.at(port + "_data" + suffix)] = leaf.to_bits();
      });
    }
  }
};

struct ports {
  std::map<std::string, std::size_t> in, out;
  explicit ports(const hls::net::design& d) {
    for (std::size_t i = 0; i < d.top().inputs.size(); ++i) in[d.top().inputs[i].name] = i;
    for (std::size_t i = 0; i < d.top().outputs.size(); ++i) out[d.top().outputs[i].name] = i;
  }
};

struct scene_streams {
  std::vector<raster::input_triangle<C, V>> triangles;
  std::vector<raster::triangle_record<C, V>> records;
  std::vector<raster::span<C, V>> spans;
  raster::frame_job<C> job;
  mutable raster::csim<C> sim;
  scene_streams() {
    const auto s = host::builtin_ir_flyby();
    host::quantise_stats q;
    job = host::to_fixed(s, host::project_frame(s, 25), host::place_textures(s), q);
    triangles = job.triangles;
    auto natural = [](const auto& a, const auto& b) { return a * b; };
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      records.push_back(raster::run_setup<C>(triangles[i]));
      const auto& r = records.back();
      if (!static_cast<bool>(r.valid)) continue;
      for (auto w = raster::walk_start<C>(r, natural); !static_cast<bool>(raster::walk_done<C>(r, w)); w = raster::walk_next<C>(r, w)) {
        hls::uint<1> nonempty;
        const auto sp = raster::walk_span<C>(r, w, raster::triangle_id<C, V>(i), nonempty);
        if (static_cast<bool>(nonempty)) spans.push_back(sp);
      }
    }
    std::vector<std::uint16_t> frame;
    sim.render(job, frame);
  }
};

const scene_streams& streams() {
  static const scene_streams s;
  return s;
}

}  // namespace

TEST(RasterBlocks, SetupParallelRandom) { expect_pass(block_cosim<setup_p>().with_rtl<Vsetup_parallel_ir_adapter, rtl_view>(), 20000); }
TEST(RasterBlocks, SetupSerialRandom) { expect_pass(block_cosim<setup_s>().with_rtl<Vsetup_serial_ir_adapter, rtl_view>(), 20000); }
TEST(RasterBlocks, WalkerRandom) { expect_pass(block_cosim<walker>().with_rtl<Vspan_walker_ir_adapter, rtl_view>(), 20000); }
TEST(RasterBlocks, InserterRandom) { expect_pass(block_cosim<inserter>().with_rtl<Vspan_inserter_ir_adapter, rtl_view>(), 20000); }
TEST(RasterBlocks, FillerRandom) { expect_pass(block_cosim<filler>().with_rtl<Vspan_filler_ir_adapter, rtl_view>(), 20000); }
TEST(RasterBlocks, SerialFillRandom) { expect_pass(block_cosim<serial>().with_rtl<Vserial_fill_ir_adapter, rtl_view>(), 20000); }
TEST(RasterBlocks, SpanFifoRandom) { expect_pass(block_cosim<span_fifo>().with_rtl<Vfifo_d4_adapter, rtl_view>(), 20000); }

TEST(RasterBlocks, SetupsOnSceneTriangles) {
  for (bool serial : {false, true}) {
    auto run = [&](auto&& cosim) {
      const ports p(cosim.design());
      feeder<raster::input_triangle<C, V>> f{"triangle", streams().triangles};
      std::mt19937 rng(1);
      tb::stimulus s = [&, f](std::uint64_t, std::vector<hls::u128>& in, const std::vector<hls::u128>& prev) mutable {
        std::fill(in.begin(), in.end(), 0);
        f.drive(p.in, p.out, in, prev, true);
        in[p.in.at("record_ready")] = rng() % 3 != 0;
      };
      expect_pass(cosim, serial ? 30000 : 2000, s);
    };
    if (serial) run(block_cosim<setup_s>().with_rtl<Vsetup_serial_ir_adapter, rtl_view>());
    else run(block_cosim<setup_p>().with_rtl<Vsetup_parallel_ir_adapter, rtl_view>());
  }
}

TEST(RasterBlocks, WalkerOnSceneRecords) {
  const auto cosim = block_cosim<walker>().with_rtl<Vspan_walker_ir_adapter, rtl_view>();
  const ports p(cosim.design());
  std::vector<raster::tagged_record<C, V>> tagged;
  for (std::size_t i = 0; i < streams().records.size(); ++i) {
    raster::tagged_record<C, V> t;
    t.rec = streams().records[i];
    t.id = raster::triangle_id<C, V>(i);
    tagged.push_back(t);
  }
  feeder<raster::tagged_record<C, V>> f{"record", tagged};
  std::mt19937 rng(2);
  auto taken = std::make_shared<std::size_t>(0);
  tb::stimulus s = [&, f, taken, last_ready = false](std::uint64_t, std::vector<hls::u128>& in,
                                                      const std::vector<hls::u128>& prev) mutable {
    if (prev[p.out.at("span_valid")] && last_ready) ++*taken;
    std::fill(in.begin(), in.end(), 0);
    f.drive(p.in, p.out, in, prev, true);
    last_ready = rng() % 4 != 0;
    in[p.in.at("span_ready")] = last_ready;
  };
  expect_pass(cosim, 3000, s);
  EXPECT_EQ(*taken, streams().spans.size());  // every span of the frame came out
}

TEST(RasterBlocks, InserterOnSceneSpansThenReadout) {
  const auto cosim = block_cosim<inserter>().with_rtl<Vspan_inserter_ir_adapter, rtl_view>();
  const ports p(cosim.design());
  std::vector<raster::span<C, V>> mine;  // the spans unit 0 gets: lines y = 0 mod N
  for (const auto& sp : streams().spans)
    if (sp.y.to_uint64() % C::insert_units == 0) mine.push_back(sp);
  feeder<raster::span<C, V>> spans{"span", mine};
  std::vector<hls::uint<4>> lines;
  for (int l = 0; l < C::height / C::insert_units; ++l) lines.push_back(hls::uint<4>(l));
  feeder<hls::uint<4>> readouts{"readout", lines};
  auto entries = std::make_shared<std::size_t>(0);
  tb::stimulus s = [&, spans, readouts, entries](std::uint64_t cycle, std::vector<hls::u128>& in,
                                                 const std::vector<hls::u128>& prev) mutable {
    if (prev[p.out.at("entry_valid")] && (cycle - 1) % 5 != 0) ++*entries;
    std::fill(in.begin(), in.end(), 0);
    in[p.in.at("clear")] = cycle == 20;
    const bool inserting = spans.next < spans.items.size() || spans.offered;
    spans.drive(p.in, p.out, in, prev, cycle > 20);
    readouts.drive(p.in, p.out, in, prev, cycle > 20 && !inserting);
    in[p.in.at("entry_ready")] = cycle % 5 != 0;
  };
  expect_pass(cosim, 8000, s);
  std::size_t expected = 0;  // the visible spans of unit 0's lines, as the C-sim has them
  for (int y = 0; y < C::height; y += C::insert_units) expected += static_cast<std::size_t>(streams().sim.line(y).count);
  EXPECT_EQ(*entries, expected);
}

TEST(RasterBlocks, FillerOnSceneSpans) {
  const auto cosim = block_cosim<filler>().with_rtl<Vspan_filler_ir_adapter, rtl_view>();
  const ports p(cosim.design());
  const auto& st = streams();
  std::vector<raster::fill_item<C, V>> items;
  for (int y = 0; y < C::height; ++y) {
    const auto& line = st.sim.line(y);
    for (int k = 0; k < line.count; ++k) {
      raster::fill_item<C, V> item;
      item.y = raster::line_y<C, V>(y);
      item.entry = line.entry[static_cast<std::size_t>(k)];
      items.push_back(item);
    }
  }
  feeder<raster::fill_item<C, V>> f{"span", items};
  const std::size_t records = st.records.size();
  auto pixels = std::make_shared<std::uint64_t>(0);
  tb::stimulus s = [&, f, pixels](std::uint64_t cycle, std::vector<hls::u128>& in, const std::vector<hls::u128>& prev) mutable {
    *pixels = static_cast<std::uint64_t>(prev[p.out.at("pixels")]);
    std::fill(in.begin(), in.end(), 0);
    auto set_leaves = [&](const std::string& prefix, auto value) {
      hls::for_each_leaf(value, [&](auto& leaf, const std::string& suffix, const std::string&) {
        in[p.in.at(prefix + suffix)] = leaf.to_bits();
      });
    };
    set_leaves("constants", st.job.constants);
    const std::uint64_t writing = cycle - 20;
    if (cycle >= 20 && writing < records) {  // the triangle table first
      in[p.in.at("table_write")] = 1;
      in[p.in.at("table_id")] = writing;
      set_leaves("table_data", raster::shading_of<C>(st.records[writing]));
    }
    f.drive(p.in, p.out, in, prev, cycle >= 20 + records);
    // Bank M0 answers the texel read of the cycle before.
    if (prev[p.out.at("texture_read")]) {
      const auto word = static_cast<std::size_t>(prev[p.out.at("texture_addr")]) - st.job.texture_base;
      in[p.in.at("texture_rdata")] = word < st.job.texture_words.size() ? st.job.texture_words[word] : 0;
    }
  };
  expect_pass(cosim, 6000, s);
  EXPECT_EQ(*pixels, static_cast<std::uint64_t>(C::width * C::height));  // the whole frame was filled
}

TEST(RasterBlocks, SerialFillOnSceneLists) {
  // The first bands of frame 25's command lists (the textured hulls are in them), the
  // command buffer answering each read the cycle after; every pixel written is the C-sim's.
  const auto cosim = block_cosim<serial>().with_rtl<Vserial_fill_ir_adapter, rtl_view>();
  const ports p(cosim.design());
  const auto& st = streams();
  const auto bands = host::fill_batches(st.job, st.sim, 3000);
  ASSERT_GT(bands.size(), 3u);
  std::vector<std::uint16_t> frame;
  st.sim.render(st.job, frame);
  struct state {
    std::size_t band = 0;
    std::uint64_t started_at = 0;
    std::vector<std::uint16_t> memory;
    long pixels = 0, wrong = 0, textured_lines = 0;
  };
  auto s = std::make_shared<state>();
  s->memory = bands[0].words;
  tb::stimulus stim = [&, s](std::uint64_t cycle, std::vector<hls::u128>& in, const std::vector<hls::u128>& prev) {
    std::fill(in.begin(), in.end(), 0);
    if (cycle > 0 && prev[p.out.at("frame_write")]) {
      const auto a = static_cast<std::size_t>(prev[p.out.at("frame_addr")]);
      ++s->pixels;
      if (static_cast<std::uint16_t>(prev[p.out.at("frame_data")]) != frame[a]) ++s->wrong;
    }
    if (cycle > 0 && prev[p.out.at("done")] && s->band + 1 < bands.size()) {
      s->memory = bands[++s->band].words;
      s->started_at = cycle + 5;
    }
    in[p.in.at("start")] = cycle == s->started_at + 10;
    if (cycle > 0 && prev[p.out.at("mem_read")]) {
      const auto a = static_cast<std::size_t>(prev[p.out.at("mem_addr")]);
      in[p.in.at("mem_rdata")] = a < s->memory.size() ? s->memory[a] : 0;
    }
  };
  expect_pass(cosim, 200000, stim);
  EXPECT_GT(s->pixels, 2000);
  EXPECT_EQ(s->wrong, 0);
  std::printf("[ cosim    ] serial fill: %ld pixels of %zu bands in 200000 cycles, every one the C-sim's\n", s->pixels, s->band + 1);
}
