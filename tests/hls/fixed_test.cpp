// Fixed-point corner cases: formats of results, quantisation ties, saturation, doubles.
#include <gtest/gtest.h>

#include <cmath>

#include "hls/types.hpp"

namespace {

using hls::overflow;
using hls::quant;

template <class T>
double to_d(const T& x) {
  return x.to_double();
}

template <quant Q>
double quantised(double v) {  // v in a format with 4 fraction bits, converted to 1 fraction bit
  const auto x = hls::from_double<hls::sfixed<12, 8>, quant::truncate, overflow::wrap>(v);
  return to_d(hls::resize<hls::sfixed<10, 9>, Q, overflow::saturate>(x));
}

}  // namespace

TEST(Fixed, ResultFormats) {
  using A = hls::sfixed<18, 3>;
  using B = hls::ufixed<10, 6>;
  using Sum = decltype(A{} + B{});
  static_assert(Sum::frac_bits == 15 && Sum::int_bits == 8 && Sum::is_signed);  // max(3, 6 + 1) + 1
  using Product = decltype(A{} * B{});
  static_assert(Product::width == 28 && Product::int_bits == 9);
  using Difference = decltype(B{} - B{});
  static_assert(Difference::is_signed && Difference::int_bits == 7);
  using Negated = decltype(-B{});
  static_assert(Negated::width == 11 && Negated::int_bits == 7 && Negated::is_signed);
  EXPECT_EQ((hls::sfixed<18, 3>::notation()), "S2.15");
  EXPECT_EQ((hls::ufixed<16, 8>::notation()), "U8.8");
}

TEST(Fixed, ExactArithmetic) {
  const auto a = hls::from_double<hls::sfixed<16, 8>, quant::truncate, overflow::wrap>(-3.25);
  const auto b = hls::from_double<hls::ufixed<8, 4>, quant::truncate, overflow::wrap>(1.5625);
  EXPECT_DOUBLE_EQ(to_d(a + b), -3.25 + 1.5625);
  EXPECT_DOUBLE_EQ(to_d(a - b), -3.25 - 1.5625);
  EXPECT_DOUBLE_EQ(to_d(a * b), -3.25 * 1.5625);
  EXPECT_DOUBLE_EQ(to_d(-a), 3.25);
  EXPECT_TRUE(static_cast<bool>(a < b));
  EXPECT_TRUE(static_cast<bool>(b == hls::from_double<hls::ufixed<12, 4>, quant::truncate, overflow::wrap>(1.5625)));
  EXPECT_DOUBLE_EQ(to_d(a >> 2), -3.25 / 4);
  // Integers take part exactly, as fixed<W, W>.
  EXPECT_DOUBLE_EQ(to_d(a + hls::sint<4>(-2)), -5.25);
}

TEST(Fixed, TruncateIsFloor) {
  EXPECT_DOUBLE_EQ(quantised<quant::truncate>(2.75), 2.5);
  EXPECT_DOUBLE_EQ(quantised<quant::truncate>(-2.75), -3.0);
  EXPECT_DOUBLE_EQ(quantised<quant::truncate>(-0.0625), -0.5);
}

TEST(Fixed, RoundHalfUpTies) {
  EXPECT_DOUBLE_EQ(quantised<quant::round_half_up>(2.25), 2.5);    // tie: up
  EXPECT_DOUBLE_EQ(quantised<quant::round_half_up>(-2.25), -2.0);  // tie: toward +inf
  EXPECT_DOUBLE_EQ(quantised<quant::round_half_up>(2.1875), 2.0);
  EXPECT_DOUBLE_EQ(quantised<quant::round_half_up>(-2.3125), -2.5);
}

TEST(Fixed, RoundEvenTies) {
  EXPECT_DOUBLE_EQ(quantised<quant::round_even>(2.25), 2.0);   // 4.5 halves -> 4
  EXPECT_DOUBLE_EQ(quantised<quant::round_even>(2.75), 3.0);   // 5.5 halves -> 6
  EXPECT_DOUBLE_EQ(quantised<quant::round_even>(-2.25), -2.0); // -4.5 -> -4
  EXPECT_DOUBLE_EQ(quantised<quant::round_even>(-2.75), -3.0); // -5.5 -> -6
  EXPECT_DOUBLE_EQ(quantised<quant::round_even>(2.3125), 2.5);
}

TEST(Fixed, SaturationBounds) {
  using T = hls::sfixed<8, 4>;  // -8 .. 7.9375
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_even, overflow::saturate>(100.0)), 7.9375);
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_even, overflow::saturate>(-100.0)), -8.0);
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_even, overflow::saturate>(7.97)), 7.9375);
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_half_up, overflow::wrap>(8.0)), -8.0);
  using U = hls::ufixed<8, 4>;
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<U, quant::truncate, overflow::saturate>(-1.0)), 0.0);
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<U, quant::truncate, overflow::saturate>(1e300)), 15.9375);
  // Resize of a wide value, both bounds.
  const auto big = hls::from_double<hls::sfixed<32, 16>, quant::truncate, overflow::wrap>(-1000.5);
  EXPECT_DOUBLE_EQ(to_d(hls::resize<T, quant::truncate, overflow::saturate>(big)), -8.0);
  EXPECT_DOUBLE_EQ(to_d(hls::resize<U, quant::truncate, overflow::saturate>(-big)), 15.9375);
  EXPECT_DOUBLE_EQ(to_d(hls::resize<hls::sint<12>, quant::truncate, overflow::saturate>(big)), -1001.0);
  EXPECT_DOUBLE_EQ(to_d(hls::resize<hls::sint<12>, quant::round_half_up, overflow::saturate>(big)), -1000.0);
}

TEST(Fixed, FromDouble) {
  using T = hls::sfixed<16, 4>;  // 12 fraction bits
  for (double v : {0.0, 1.0, -1.0, 3.14159265, -7.999, 0.000244140625, -0.000122}) {
    const double back = to_d(hls::from_double<T, quant::round_even, overflow::saturate>(v));
    EXPECT_NEAR(back, v, std::ldexp(1.0, -13) + 1e-15) << v;
  }
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_even, overflow::saturate>(0x1p-13)), 0.0);   // tie to even
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_even, overflow::saturate>(3 * 0x1p-13)), 0x1p-11);
  EXPECT_DOUBLE_EQ(to_d(hls::from_double<T, quant::round_half_up, overflow::saturate>(-0x1p-13)), 0.0);
  EXPECT_THROW((hls::from_double<T, quant::truncate, overflow::wrap>(NAN)), std::domain_error);
  EXPECT_EQ((hls::from_double<hls::sint<8>, quant::truncate, overflow::wrap>(300.0)).to_int64(), 44);
  EXPECT_EQ((hls::from_double<hls::uint<8>, quant::truncate, overflow::wrap>(-1.0)).to_int64(), 255);
}

TEST(Fixed, WideningIsImplicit) {
  const auto a = hls::from_double<hls::ufixed<8, 4>, quant::truncate, overflow::wrap>(3.5);
  const hls::sfixed<16, 8> b = a;  // more bits on both sides, signed
  EXPECT_DOUBLE_EQ(to_d(b), 3.5);
  const hls::sfixed<12, 6> c = hls::sint<5>(-9);
  EXPECT_DOUBLE_EQ(to_d(c), -9.0);
}

// Raw integers: a fixed-point value's bits as an integer and back, its integer part, and
// bits of its integer part; an integer is its own raw integer.
TEST(Fixed, RawIntegersAndIntegerParts) {
  using T = hls::sfixed<16, 7>;  // S6.9
  const auto x = hls::from_double<T, quant::truncate, overflow::wrap>(-5.25);
  EXPECT_EQ(hls::raw(x).to_int64(), -5.25 * 512);
  static_assert(std::is_same_v<decltype(hls::raw(x)), hls::sint<16>>);
  EXPECT_EQ(hls::raw(hls::sint<5>(-3)).to_int64(), -3);
  // from_raw: the low bits of an integer reinterpreted in T's format (wrapped to its width).
  const auto back = hls::from_raw<T>(hls::sint<20>(-5 * 512 - 128));
  static_assert(std::is_same_v<decltype(back), const T>);
  EXPECT_DOUBLE_EQ(to_d(back), -5.25);
  EXPECT_DOUBLE_EQ(to_d(hls::from_raw<T>(hls::uint<17>(0x10000 + 3 * 512))), 3.0);  // bit 16 wraps away
  EXPECT_EQ((hls::from_raw<hls::uint<4>>(hls::uint<8>(0x35))).to_int64(), 5);
  // floor_int: floor(x) in x's width; an integer stays as it is.
  EXPECT_EQ(hls::floor_int(x).to_int64(), -6);
  static_assert(std::is_same_v<decltype(hls::floor_int(x)), hls::sint<16>>);
  EXPECT_EQ(hls::floor_int(hls::from_double<T, quant::truncate, overflow::wrap>(5.75)).to_int64(), 5);
  EXPECT_EQ(hls::floor_int(hls::sint<8>(-7)).to_int64(), -7);
  // integer_bits: bits of x, 0 the units: -5.25 is ...11010.11.
  EXPECT_EQ((hls::integer_bits<2, 0>(x)).to_int64(), 2);
  EXPECT_EQ((hls::integer_bits<0, -1>(hls::from_double<T, quant::truncate, overflow::wrap>(2.5))).to_int64(), 1);
  EXPECT_EQ((hls::integer_bits<3, 1>(hls::uint<8>(0x5a))).to_int64(), 5);
}

// A lossy conversion does not exist as far as the traits and overload resolution can tell
// (it is a deleted overload), so a call picks the overload that keeps every value.
namespace {
[[maybe_unused]] int width_taken(hls::uint<8>) { return 8; }
int width_taken(hls::uint<16>) { return 16; }
template <class D>
int traced_width_taken(hls::uint<8, D>) { return 8; }
template <class D>
int traced_width_taken(hls::uint<16, D>) { return 16; }
}  // namespace

TEST(Conversions, TraitsTellTheTruthAndOverloadsPickTheLosslessOne) {
  using hls::sint;
  using hls::uint;
  static_assert(std::is_convertible_v<uint<8>, uint<9>>);
  static_assert(!std::is_convertible_v<uint<9>, uint<8>>);
  static_assert(!std::is_constructible_v<uint<8>, uint<9>>);
  static_assert(!std::is_assignable_v<uint<8>&, uint<9>>);
  static_assert(!std::is_convertible_v<sint<8>, uint<16>>);  // signed to unsigned
  static_assert(std::is_convertible_v<uint<8>, sint<9>>);
  static_assert(!std::is_convertible_v<uint<9, hls::traced_domain>, uint<8, hls::traced_domain>>);
  static_assert(std::is_convertible_v<uint<8, hls::traced_domain>, uint<9, hls::traced_domain>>);
  static_assert(!std::is_convertible_v<hls::sfixed<16, 8>, hls::sfixed<12, 8>>);
  static_assert(!std::is_assignable_v<hls::sfixed<12, 8>&, hls::sfixed<16, 8>>);
  static_assert(std::is_convertible_v<hls::sfixed<12, 8>, hls::sfixed<16, 8>>);
  EXPECT_EQ(width_taken(uint<9>(300)), 16);
  EXPECT_EQ(traced_width_taken<hls::value_domain>(uint<9>(300)), 16);
}
