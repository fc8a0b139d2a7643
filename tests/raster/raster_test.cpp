// The infrared pipeline's bars and contracts: PSNR against the reference on every frame of
// the fly-by, bank ownership, command-list packing, the walker unit, the sensor stage.
#include <gtest/gtest.h>

#include <random>

#include "host/image.hpp"
#include "host/to_fixed.hpp"
#include "raster/csim.hpp"
#include "raster/packing.hpp"
#include "raster/walker_unit.hpp"
#include "reference/reference.hpp"
#include "tb/board.hpp"

namespace {

using C = tailor::raster::ir_config;
using V = hls::value_domain;

template <class T>
T random_value(std::mt19937_64& rng) {
  T t;
  hls::for_each_leaf(t, [&](auto& leaf, const std::string&, const std::string&) {
    using N = std::remove_cvref_t<decltype(leaf)>;
    leaf = N::from_bits((static_cast<hls::u128>(rng()) << 64) | rng());
  });
  return t;
}

}  // namespace

TEST(Infrared, PsnrAgainstTheReferenceOnEveryFrame) {
  const auto s = tailor::host::builtin_ir_flyby();
  const auto t = tailor::host::place_textures(s);
  tailor::raster::csim<C> sim;
  double worst = 1e9;
  for (int f = 0; f < s.frames; ++f) {
    const auto g = tailor::host::project_frame(s, f);
    tailor::host::quantise_stats q;
    const auto job = tailor::host::to_fixed(s, g, t, q);
    std::vector<std::uint16_t> frame;
    const auto n = sim.render(job, frame);
    EXPECT_EQ(n.pixels, C::width * C::height);
    EXPECT_EQ(n.spans_dropped, 0);
    const double p = tailor::host::psnr({C::width, C::height, frame}, tailor::reference::render(s, g));
    worst = std::min(worst, p);
    EXPECT_GE(p, 45.0) << "frame " << f;
  }
  std::printf("[ psnr     ] worst frame %.2f dB (bar 45 dB)\n", worst);
}

TEST(Infrared, SensorStageIsDeterministicAndBounded) {
  std::vector<std::uint16_t> flat(C::width * C::height, 8000);
  const auto a = tailor::raster::csim<C>::sensor(flat, 7, 3);
  const auto b = tailor::raster::csim<C>::sensor(flat, 7, 3);
  const auto c = tailor::raster::csim<C>::sensor(flat, 8, 3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (auto v : a) {
    EXPECT_GE(v, 8000 - 63);
    EXPECT_LE(v, 8000 + 63);
  }
  std::vector<std::uint16_t> bright(C::width * C::height, 16383);
  for (auto v : tailor::raster::csim<C>::sensor(bright, 1, 0)) EXPECT_LE(v, 16383);
}

TEST(Board, TheSideThatDoesNotOwnABankCannotTouchIt) {
  tailor::tb::board b;
  b.host_write(1, 10, {1, 2, 3});
  EXPECT_EQ(b.peek(1, 11), 2u);
  std::array<tailor::tb::bank_access, 4> write{};
  write[1] = {11, 99, 0xf, true, false};
  b.fpga_cycle(write);  // the host still owns bank 1
  EXPECT_EQ(b.peek(1, 11), 2u);
  EXPECT_EQ(b.counters().violations, 1);
  b.give(1, tailor::tb::bank_owner::fpga);
  b.fpga_cycle(write);
  EXPECT_EQ(b.peek(1, 11), 99u);
  b.host_write(1, 11, {5});  // now the host is the one without the bank
  EXPECT_EQ(b.peek(1, 11), 99u);
  EXPECT_EQ(b.counters().violations, 2);
  write[1] = {12, 0xaabbccdd, 0x2, true, false};  // byte enables: byte 1 only
  b.fpga_cycle(write);
  EXPECT_EQ(b.peek(1, 12), 0x0000cc00u | 3u);
  write[1] = {600000, 1, 0xf, true, false};
  b.fpga_cycle(write);
  EXPECT_EQ(b.counters().out_of_range, 1);
  EXPECT_GT(b.dma_cycles(), 0);
}

TEST(Packing, RoundTrips) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 200; ++i) {
    const auto t = random_value<tailor::raster::input_triangle<C, V>>(rng);
    const auto words = tailor::raster::pack(t);
    ASSERT_EQ(words.size(), static_cast<std::size_t>(tailor::raster::packed_words<decltype(t)>));
    std::array<hls::uint<32>, 24> w{};
    for (std::size_t k = 0; k < words.size(); ++k) w[k] = hls::uint<32>(words[k]);
    EXPECT_EQ(hls::leaf_bits(tailor::raster::unpack<tailor::raster::input_triangle<C, V>>(w)), hls::leaf_bits(t));
    const auto r = random_value<tailor::raster::shading_record<C, V>>(rng);
    const auto rw = tailor::raster::pack(r);
    std::array<hls::uint<32>, 28> w2{};
    for (std::size_t k = 0; k < rw.size(); ++k) w2[k] = hls::uint<32>(rw[k]);
    EXPECT_EQ(hls::leaf_bits(tailor::raster::unpack<tailor::raster::shading_record<C, V>>(w2)), hls::leaf_bits(r));
  }
}

TEST(Walker, UnitEmitsTheSpansOfTheWalk) {
  const auto s = tailor::host::builtin_ir_flyby();
  tailor::host::quantise_stats q;
  const auto job = tailor::host::to_fixed(s, tailor::host::project_frame(s, 10), tailor::host::place_textures(s), q);
  std::vector<tailor::raster::triangle_record<C, V>> records;
  for (const auto& t : job.triangles) records.push_back(tailor::raster::run_setup<C>(t));
  std::vector<std::vector<hls::u128>> want, got;
  auto natural = [](const auto& a, const auto& b) { return a * b; };
  for (std::size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    if (!static_cast<bool>(r.valid)) continue;
    for (auto w = tailor::raster::walk_start<C>(r, natural); !static_cast<bool>(tailor::raster::walk_done<C>(r, w));
         w = tailor::raster::walk_next<C>(r, w)) {
      hls::uint<1> nonempty;
      const auto sp = tailor::raster::walk_span<C>(r, w, tailor::raster::triangle_id<C, V>(i), nonempty);
      if (static_cast<bool>(nonempty)) want.push_back(hls::leaf_bits(sp));
    }
  }
  tailor::raster::span_walker<C, V> unit;
  std::mt19937 rng(3);
  std::size_t next = 0;
  for (int cycle = 0; cycle < 40000 && got.size() < want.size(); ++cycle) {
    unit.in.valid = hls::uint<1>(next < records.size());
    if (next < records.size()) {
      unit.in.data.rec = records[next];
      unit.in.data.id = tailor::raster::triangle_id<C, V>(next);
    }
    unit.out.ready = hls::uint<1>(rng() % 4 != 0);
    unit.tick();
    if (static_cast<bool>(unit.out.valid & unit.out.ready)) got.push_back(hls::leaf_bits(static_cast<const tailor::raster::span<C, V>&>(unit.out.data)));
    if (static_cast<bool>(unit.in.valid & unit.in.ready)) ++next;
    unit.commit();
  }
  EXPECT_EQ(got, want);
}
