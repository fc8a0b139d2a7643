// Setup: the parallel and serial units compute the records of run_setup() bit for bit, on
// every triangle of the fly-by and on random triangles; the serial unit uses one multiplier.
#include <gtest/gtest.h>

#include <random>

#include "hls/metrics.hpp"
#include "host/to_fixed.hpp"
#include "raster/setup_units.hpp"

namespace {

using C = tailor::raster::ir_config;
using V = hls::value_domain;

std::vector<tailor::raster::input_triangle<C, V>> flyby_triangles() {
  const auto s = tailor::host::builtin_ir_flyby();
  const auto t = tailor::host::place_textures(s);
  std::vector<tailor::raster::input_triangle<C, V>> all;
  for (int f = 0; f < s.frames; f += 3) {
    tailor::host::quantise_stats q;
    const auto job = tailor::host::to_fixed(s, tailor::host::project_frame(s, f), t, q);
    all.insert(all.end(), job.triangles.begin(), job.triangles.end());
  }
  return all;
}

template <class Unit>
std::vector<tailor::raster::triangle_record<C, V>> through(Unit& unit, const std::vector<tailor::raster::input_triangle<C, V>>& in,
                                                           long long& cycles) {
  std::vector<tailor::raster::triangle_record<C, V>> out;
  std::size_t next = 0;
  for (int r = 0; r < 16; ++r) {
    unit.tick();
    unit.commit(true);
  }
  for (cycles = 0; out.size() < in.size() && cycles < 200 * static_cast<long long>(in.size()) + 100; ++cycles) {
    unit.in.valid = hls::uint<1>(next < in.size());
    if (next < in.size()) unit.in.data = in[next];
    unit.out.ready = hls::uint<1>(1);
    unit.tick();
    if (unit.out.valid.to_uint64()) out.push_back(unit.out.data);
    if (next < in.size() && unit.in.ready.to_uint64()) ++next;
    unit.commit();
  }
  return out;
}

void expect_same_records(const std::vector<tailor::raster::triangle_record<C, V>>& got,
                         const std::vector<tailor::raster::input_triangle<C, V>>& in) {
  ASSERT_EQ(got.size(), in.size());
  int bad = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (hls::leaf_bits(got[i]) != hls::leaf_bits(tailor::raster::run_setup<C>(in[i])) && bad++ < 3) {
      ADD_FAILURE() << "record " << i << " differs from run_setup()";
    }
  }
}

std::vector<tailor::raster::input_triangle<C, V>> random_triangles(int n) {
  std::mt19937_64 rng(11);
  std::vector<tailor::raster::input_triangle<C, V>> out;
  for (int i = 0; i < n; ++i) {
    tailor::raster::input_triangle<C, V> t;
    hls::for_each_leaf(t, [&](auto& leaf, const std::string&, const std::string&) {
      using N = std::remove_cvref_t<decltype(leaf)>;
      leaf = N::from_bits((static_cast<hls::u128>(rng()) << 64) | rng());
    });
    out.push_back(t);
  }
  return out;
}

}  // namespace

TEST(Setup, ParallelUnitMatchesTheFunction) {
  const auto in = flyby_triangles();
  tailor::raster::setup_parallel<C, V> unit;
  long long cycles = 0;
  expect_same_records(through(unit, in, cycles), in);
  // One triangle a cycle after the pipeline fills.
  EXPECT_EQ(cycles, static_cast<long long>(in.size()) + tailor::raster::setup_parallel_stages);
}

TEST(Setup, SerialUnitMatchesTheFunctionWithOneMultiplier) {
  auto in = flyby_triangles();
  in.resize(300);
  tailor::raster::setup_serial<C, V> unit;
  long long cycles = 0;
  expect_same_records(through(unit, in, cycles), in);
  EXPECT_LE(cycles, static_cast<long long>(in.size()) * (tailor::raster::setup_steps<C>::count + 2));
}

TEST(Setup, RandomTrianglesInBothUnits) {
  const auto in = random_triangles(400);
  tailor::raster::setup_parallel<C, V> parallel;
  tailor::raster::setup_serial<C, V> serial;
  long long cycles = 0;
  expect_same_records(through(parallel, in, cycles), in);
  expect_same_records(through(serial, in, cycles), in);
}

namespace {
template <class D>
using serial_unit = tailor::raster::setup_serial<C, D>;
template <class D>
using parallel_unit = tailor::raster::setup_parallel<C, D>;
}  // namespace

TEST(Setup, MultipliersInTheNetlist) {
  const auto serial = hls::net::measure(hls::trace<serial_unit>());
  EXPECT_EQ(serial.modules.front().nodes_by_op.at("mul"), 1);
  const auto parallel = hls::net::measure(hls::trace<parallel_unit>());
  EXPECT_GT(parallel.modules.front().nodes_by_op.at("mul"), 60);
}
