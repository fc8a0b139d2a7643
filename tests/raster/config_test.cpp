// Configurations as data: the infrared preset's derived widths are the ones its Verilog was
// built with, and the setup and span walk, written once, stay exact at the
// geometric-visualisation preset's widths (512x384, 16 fraction bits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "raster/setup_units.hpp"
#include "raster/shade.hpp"
#include "raster/spans.hpp"

namespace {

namespace r = tailor::raster;
using V = hls::value_domain;

TEST(Configuration, InfraredWidthsAreTheRecordedOnes) {
  using C = r::ir_config;
  using F = r::formats<C>;
  // The shipped Verilog was emitted with these (rtl.up_to_date checks the rest bit for bit).
  EXPECT_EQ(C::x_bits, 7);
  EXPECT_EQ(C::group_bits, 5);
  EXPECT_EQ(C::lane_bits, 4);
  EXPECT_EQ(C::pixel_bits, 14);
  EXPECT_EQ(C::frac_bits, 9);
  EXPECT_EQ(F::gradient, 34);
  EXPECT_EQ(F::plane, 52);
  EXPECT_EQ(F::offset, 50);
  EXPECT_EQ(F::products, 62);
  EXPECT_EQ(F::line, 12);
  EXPECT_EQ(F::record_line, 11);
  EXPECT_EQ(F::slope_per_subpixel, 32);
  EXPECT_EQ(F::slope, 40);
  EXPECT_EQ(F::weight, 34);
}

TEST(Configuration, GeometricVisualisationWidthsFollowFromItsChoices) {
  using C = r::gv_config;
  using F = r::formats<C>;
  EXPECT_EQ(C::x_bits, 9);
  EXPECT_EQ(C::y_bits, 9);
  EXPECT_EQ(C::pixel_bits, 15);
  EXPECT_EQ(C::spec.pixel.per_word(), 2);
  EXPECT_EQ(C::groups_per_line, 256);
  EXPECT_EQ(C::group_bits, 8);
  EXPECT_EQ(C::frac_bits, 16);
  EXPECT_EQ(C::coord_bits, 17);
  EXPECT_EQ(F::gradient, 41);
  EXPECT_EQ(F::plane, 60);
  EXPECT_EQ(F::line, 13);
}

// A random triangle whose vertices lie in the frame widened by a quarter on each side (the
// guard band clips nothing there), with random attributes in the vertex format.
template <class C>
r::input_triangle<C, V> random_triangle(std::mt19937_64& rng, int attribute_range) {
  constexpr int S = C::subpixel_bits;
  std::uniform_int_distribution<long long> x(-C::width / 4 << S, (C::width + C::width / 4) << S);
  std::uniform_int_distribution<long long> y(-C::height / 4 << S, (C::height + C::height / 4) << S);
  std::uniform_int_distribution<long long> a(0, attribute_range);
  r::input_triangle<C, V> t;
  for (auto* v : {&t.v0, &t.v1, &t.v2}) {
    v->x = hls::sint<C::coord_bits>(x(rng));
    v->y = hls::sint<C::coord_bits>(y(rng));
    for (auto& value : v->a) value = hls::sint<r::attribute_width>(a(rng));
  }
  return t;
}

struct exact_triangle {
  double x[3], y[3];
  double det() const { return (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]); }
  // Counter-clockwise on screen with y down is positive, as setup has it.
  double twice_area() const { return -det(); }
  // Barycentric weights of a point.
  std::array<double, 3> weights(double px, double py) const {
    const double d = det();
    const double w1 = ((px - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (py - y[0])) / d;
    const double w2 = ((x[1] - x[0]) * (py - y[0]) - (px - x[0]) * (y[1] - y[0])) / d;
    return {1 - w1 - w2, w1, w2};
  }
};

template <class C>
exact_triangle exact_of(const r::input_triangle<C, V>& t) {
  const double unit = 1 << C::subpixel_bits;
  exact_triangle e;
  const r::tri_vertex<C, V>* v[3] = {&t.v0, &t.v1, &t.v2};
  for (int k = 0; k < 3; ++k) {
    e.x[k] = static_cast<double>(v[k]->x.to_int64()) / unit;
    e.y[k] = static_cast<double>(v[k]->y.to_int64()) / unit;
  }
  return e;
}

// Fraction bits per attribute group: colour gradients with 8, texture and depth with 16.
constexpr r::configuration coarse_colour_spec = [] {
  r::configuration k = r::gv_spec;
  k.name = "gv_coarse_colour";
  k.fraction.colour = 8;
  return k;
}();
struct coarse_colour_config : r::configured<coarse_colour_spec> {};

TEST(Configuration, EachAttributeGroupInterpolatesWithItsOwnFractionBits) {
  using C = coarse_colour_config;
  using A = r::attributes<C>;
  static_assert(A::count == 6 && A::fraction_bits(r::attr_red) == 8 && A::fraction_bits(r::attr_s) == 16);
  std::mt19937_64 rng(5);
  int fine_texture = 0;
  for (int i = 0; i < 50; ++i) {
    const auto t = random_triangle<C>(rng, (1 << 16) - 1);
    const auto record = r::run_setup<C>(t);
    for (int a = 0; a < A::count; ++a) {
      const long long below = (1LL << (C::frac_bits - A::fraction_bits(a))) - 1;  // bits the group does without
      for (const auto g : {hls::raw(record.planes[a].dx).to_int64(), hls::raw(record.planes[a].dy).to_int64()}) {
        if (A::group(a) == r::attribute_group::colour) EXPECT_EQ(g & 0xff, 0) << A::name(a);
        EXPECT_EQ(g & below, 0) << A::name(a);
        if (A::group(a) == r::attribute_group::texture && (g & 0xff) != 0) ++fine_texture;
      }
    }
  }
  EXPECT_GT(fine_texture, 50);  // the texture group keeps its 16
}

template <class C>
class SetupAtConfiguration : public ::testing::Test {};
using configurations = ::testing::Types<r::ir_config, r::gv_config>;
TYPED_TEST_SUITE(SetupAtConfiguration, configurations);

// Every plane, evaluated at the centres of the pixels it covers, is the exact barycentric
// interpolation of the vertex attributes, to the precision of the datapath's gradients.
TYPED_TEST(SetupAtConfiguration, PlanesInterpolateExactly) {
  using C = TypeParam;
  constexpr int F = r::formats<C>::F;
  std::mt19937_64 rng(C::width * 7 + C::frac_bits);
  const int range = (1 << 16) - 1;  // 16-bit colour channels, q and texel coordinates alike
  double worst = 0;
  long long samples = 0;
  for (int i = 0; i < 300; ++i) {
    const auto t = random_triangle<C>(rng, range);
    const auto record = r::run_setup<C>(t);
    const auto e = exact_of<C>(t);
    if (!record.valid.to_uint64() || e.twice_area() < 64) continue;  // clockwise, or a sliver
    const r::tri_vertex<C, V>* v[3] = {&t.v0, &t.v1, &t.v2};
    for (int s = 0; s < 64; ++s) {
      const int px = static_cast<int>(rng() % C::width), py = static_cast<int>(rng() % C::height);
      const auto w = e.weights(px + 0.5, py + 0.5);
      if (std::min({w[0], w[1], w[2]}) < 0) continue;  // outside
      for (int a = 0; a < r::attributes<C>::count; ++a) {
        double expected = 0;
        for (int k = 0; k < 3; ++k) expected += w[k] * static_cast<double>(v[k]->a[a].to_int64());
        const auto got = r::plane_value<C>(record.planes[a], hls::uint<C::x_bits>(px), r::line_y<C, V>(py),
                                           r::natural_product{});
        worst = std::max(worst, std::abs(got.to_double() - expected));
        ++samples;
      }
    }
  }
  ASSERT_GT(samples, 2000);
  // The barycentric gradients carry weight_frac fraction bits a pixel, so an attribute's error
  // grows with its range and the distance from the vertex, up to the guard band's diagonal;
  // then rounding to F fraction bits. An overflowed width would be wrong by far more.
  const double reach = 1.5 * std::hypot(C::width, C::height);
  const double bound = 2 * range * reach * std::ldexp(1.0, -r::formats<C>::weight_frac) + std::ldexp(1.0, 1 - F);
  EXPECT_LT(worst, bound) << C::name << ": the worst plane error over " << samples << " samples";
  std::printf("[ %s ] worst plane error %.6f attribute units (bound %.6f) over %lld samples\n", C::name, worst, bound, samples);
}

// The walk's spans are the pixels whose centres the exact triangle covers, on every line.
TYPED_TEST(SetupAtConfiguration, SpansCoverThePixelCentres) {
  using C = TypeParam;
  std::mt19937_64 rng(C::height * 5 + 1);
  long long pixels = 0, differing = 0;
  for (int i = 0; i < 200; ++i) {
    const auto t = random_triangle<C>(rng, 255);
    const auto record = r::run_setup<C>(t);
    const auto e = exact_of<C>(t);
    if (e.twice_area() <= 0) continue;
    ASSERT_TRUE(record.valid.to_uint64() || e.twice_area() < 1e-3 ||
                std::max({e.y[0], e.y[1], e.y[2]}) < 0.5 || std::min({e.y[0], e.y[1], e.y[2]}) > C::height - 0.5);
    if (!record.valid.to_uint64()) continue;
    auto walk = r::walk_start<C>(record, r::natural_product{});
    int lines = 0;
    for (; !r::walk_done<C>(record, walk).to_uint64(); walk = r::walk_next<C>(record, walk), ++lines) {
      hls::uint<1> nonempty;
      const auto s = r::walk_span<C>(record, walk, r::triangle_id<C, V>(0), nonempty);
      const int y = static_cast<int>(walk.y.to_int64());
      ASSERT_GE(y, 0);
      ASSERT_LT(y, C::height);
      int covered = 0, first = -1, last = -1;
      for (int x = 0; x < C::width; ++x) {
        const auto w = e.weights(x + 0.5, y + 0.5);
        if (std::min({w[0], w[1], w[2]}) >= 0) {
          ++covered;
          if (first < 0) first = x;
          last = x;
        }
      }
      pixels += covered;
      if (!nonempty.to_uint64()) {
        differing += covered;
        continue;
      }
      const int x0 = static_cast<int>(s.x0.to_uint64()), x1 = static_cast<int>(s.x1.to_uint64());
      if (covered == 0) {
        differing += x1 - x0 + 1;
        continue;
      }
      differing += std::abs(x0 - first) + std::abs(x1 - last);
    }
    ASSERT_LE(lines, C::height);
  }
  ASSERT_GT(pixels, 100000);
  // Edges are exact to 2^-16 sub-pixel: only centres within that of an edge may differ.
  EXPECT_LE(differing, pixels / 20000) << C::name << ": " << differing << " of " << pixels << " pixels";
  std::printf("[ %s ] %lld of %lld covered pixels differ from exact coverage\n", C::name, differing, pixels);
}

// Both setup units, instantiated at the configuration, make run_setup()'s records.
template <class Unit, class C>
void expect_unit_matches_the_function(Unit& unit, const std::vector<r::input_triangle<C, V>>& in) {
  std::size_t next = 0, matched = 0;
  for (long long cycle = 0; matched < in.size() && cycle < 100 * static_cast<long long>(in.size()) + 100; ++cycle) {
    unit.in.valid = hls::uint<1>(next < in.size());
    if (next < in.size()) unit.in.data = in[next];
    unit.out.ready = hls::uint<1>(1);
    unit.tick();
    if (unit.out.valid.to_uint64()) {
      const r::triangle_record<C, V> got = unit.out.data;
      ASSERT_EQ(hls::leaf_bits(got), hls::leaf_bits(r::run_setup<C>(in[matched]))) << "record " << matched;
      ++matched;
    }
    if (next < in.size() && unit.in.ready.to_uint64()) ++next;
    unit.commit();
  }
  EXPECT_EQ(matched, in.size());
}

TYPED_TEST(SetupAtConfiguration, BothUnitsMakeTheFunctionsRecords) {
  using C = TypeParam;
  std::mt19937_64 rng(3);
  std::vector<r::input_triangle<C, V>> in;
  for (int i = 0; i < 40; ++i) in.push_back(random_triangle<C>(rng, (1 << 16) - 1));
  r::setup_parallel<C, V> parallel;
  r::setup_serial<C, V> serial;
  for (int i = 0; i < 16; ++i) parallel.tick(), parallel.commit(true), serial.tick(), serial.commit(true);
  expect_unit_matches_the_function(parallel, in);
  expect_unit_matches_the_function(serial, in);
}

}  // namespace
