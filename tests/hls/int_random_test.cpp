// Random operands for wide integer types (up to 128 bits) against a 256-bit reference.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <utility>

#include "hls/types.hpp"
#include "tests/support/wide_ref.hpp"

namespace {

using tailor::test::wide;
using hls::u128;

template <class T>
wide ref_of(const T& x) {
  return wide::from_bits(x.to_bits(), T::width, T::is_signed);
}

template <int W1, bool S1, int W2, bool S2>
void check_random(int samples) {
  using A = hls::int_t<W1, S1>;
  using B = hls::int_t<W2, S2>;
  std::mt19937_64 rng(W1 * 1000 + W2 * 10 + S1 * 2 + S2);
  auto random_bits = [&] {
    u128 v = (static_cast<u128>(rng()) << 64) | rng();
    // Bias towards the edges: zero, all ones, the sign bit alone.
    switch (rng() % 8) {
      case 0: return u128{0};
      case 1: return ~u128{0};
      case 2: return u128{1} << 127;
      default: return v >> (rng() % 128);
    }
  };
  int failures = 0;
  auto expect_same = [&](const char* what, const auto& got, const wide& want, u128 a, u128 b) {
    using R = std::remove_cvref_t<decltype(got)>;
    const bool ok = want.fits(R::width, R::is_signed) && ref_of(got) == want;
    if (!ok && failures++ < 5) {
      ADD_FAILURE() << what << " on widths " << W1 << (S1 ? "s" : "u") << ", " << W2 << (S2 ? "s" : "u") << " a=0x"
                    << std::hex << static_cast<std::uint64_t>(a) << " b=0x" << static_cast<std::uint64_t>(b);
    }
  };
  for (int i = 0; i < samples; ++i) {
    const A x = A::from_bits(random_bits());
    const B y = B::from_bits(random_bits());
    const wide a = ref_of(x), b = ref_of(y);
    const u128 ab = x.to_bits(), bb = y.to_bits();
    if constexpr (hls::rules::minus_width(W1, S1, W2, S2) <= 128) {
      expect_same("+", x + y, a + b, ab, bb);
      expect_same("-", x - y, a - b, ab, bb);
    }
    if constexpr (W1 + W2 <= 128) expect_same("*", x * y, a * b, ab, bb);
    if constexpr (hls::rules::logic_width(W1, S1, W2, S2) <= 128) {
      expect_same("&", x & y, a & b, ab, bb);
      expect_same("|", x | y, a | b, ab, bb);
      expect_same("^", x ^ y, a ^ b, ab, bb);
    }
    if constexpr (W1 < 128) expect_same("neg", -x, -a, ab, 0);
    EXPECT_EQ(static_cast<bool>(x < y), a < b);
    EXPECT_EQ(static_cast<bool>(x == y), a == b);
    EXPECT_EQ(static_cast<bool>(x >= y), !(a < b));
    if constexpr (W1 + W2 <= 128) {
      const auto c = hls::cat(x, y);
      EXPECT_EQ(c.to_bits() >> W2, x.to_bits());
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace

TEST(IntRandom, WideWidths) {
  constexpr int n = 20000;
  check_random<13, true, 29, false>(n);
  check_random<31, false, 33, true>(n);
  check_random<63, true, 64, true>(n);
  check_random<64, false, 64, false>(n);
  check_random<64, true, 64, false>(n);
  check_random<65, true, 63, false>(n);
  check_random<100, false, 27, true>(n);
  check_random<127, true, 1, false>(n);
  check_random<126, false, 1, true>(n);
  check_random<128, false, 128, false>(n);
  check_random<128, true, 128, true>(n);
  check_random<96, true, 32, true>(n);
}

TEST(IntRandom, NativeConstructionIsChecked) {
  EXPECT_THROW(hls::uint<8>(256), std::out_of_range);
  EXPECT_THROW(hls::uint<8>(-1), std::out_of_range);
  EXPECT_THROW(hls::sint<8>(128), std::out_of_range);
  EXPECT_NO_THROW(hls::sint<8>(-128));
  EXPECT_EQ(hls::uint<64>(~0ULL).to_uint64(), ~0ULL);
  EXPECT_EQ(hls::sint<128>::min().to_bits(), hls::u128{1} << 127);
}

TEST(IntRandom, TriviallyCopyable) {
  static_assert(std::is_trivially_copyable_v<hls::uint<18>>);
  static_assert(std::is_trivially_copyable_v<hls::sint<100>>);
  static_assert(std::is_trivially_copyable_v<hls::sfixed<18, 3>>);
  static_assert(sizeof(hls::sint<18>) == 8 && sizeof(hls::uint<65>) == 16);
  constexpr auto c = hls::sint<10>(3) * hls::sint<10>(-7) + hls::uint<4>(5);
  static_assert(c.to_int64() == -16, "operators are constexpr");
}

namespace {

// bit<I>(), x[i] and cat() read one native word up to 64 bits: against the 128-bit bits.
template <int W, bool S>
void check_bits(std::mt19937_64& rng) {
  using T = hls::int_t<W, S>;
  for (int n = 0; n < 200; ++n) {
    const u128 raw = (static_cast<u128>(rng()) << 64) | rng();
    const T x = T::from_bits(n % 4 == 0 ? ~u128{0} : n % 4 == 1 ? u128{1} << (W - 1) : raw);
    const u128 bits = x.to_bits();
    auto bit_is = [&]<int I>() {
      EXPECT_EQ(hls::bit<I>(x).to_uint64(), static_cast<std::uint64_t>((bits >> I) & 1)) << W << " bit " << I;
    };
    [&]<std::size_t... I>(std::index_sequence<I...>) { (bit_is.template operator()<static_cast<int>(I)>(), ...); }(std::make_index_sequence<W>{});
    for (int i = 0; i < W; ++i) EXPECT_EQ(x[i].to_uint64(), static_cast<std::uint64_t>((bits >> i) & 1)) << W << " [" << i << "]";
    const hls::sint<5> small = hls::sint<5>::from_bits(rng());
    const auto c = hls::cat(small, x, hls::uint<3>::from_bits(rng()));
    static_assert(decltype(c)::width == W + 8 && !decltype(c)::is_signed);
    const u128 want = (((small.to_bits() << W) | bits) << 3) | (c.to_bits() & 7);
    EXPECT_EQ(c.to_bits(), want) << W;
    EXPECT_EQ(c.raw(), static_cast<typename decltype(c)::storage>(want)) << W << ": not canonical";
  }
  EXPECT_THROW(T::from_bits(0)[W], std::out_of_range);
  EXPECT_THROW(T::from_bits(0)[-1], std::out_of_range);
}

}  // namespace

TEST(IntRandom, BitsAndConcatenation) {
  std::mt19937_64 rng(3);
  check_bits<1, false>(rng);
  check_bits<7, true>(rng);
  check_bits<29, false>(rng);
  check_bits<36, true>(rng);
  check_bits<56, true>(rng);
  check_bits<56, false>(rng);
  check_bits<57, false>(rng);  // the concatenation is 65 bits: the 128-bit path
  check_bits<64, true>(rng);
  check_bits<64, false>(rng);
  check_bits<65, true>(rng);
  check_bits<100, false>(rng);
}
