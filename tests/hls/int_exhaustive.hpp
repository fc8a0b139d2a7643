// Exhaustive check of every integer operator for all operand pairs up to 8 bits, against
// exact int64 arithmetic; included by one test file per signedness of the left operand.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <utility>

#include "hls/types.hpp"

namespace tailor::test {

template <int W, bool S>
constexpr long long lo_of() { return S ? -(1LL << (W - 1)) : 0; }
template <int W, bool S>
constexpr long long hi_of() { return S ? (1LL << (W - 1)) - 1 : (1LL << W) - 1; }

template <class T>
long long value_of(const T& x) { return T::is_signed ? x.to_int64() : static_cast<long long>(x.to_uint64()); }

// The exact value v, reduced to W bits of signedness S (what a wrap does).
template <int W, bool S>
long long wrapped(long long v) {
  const unsigned long long m = (1ULL << W) - 1;
  unsigned long long bits = static_cast<unsigned long long>(v) & m;
  if (S && (bits >> (W - 1))) return static_cast<long long>(bits | ~m);
  return static_cast<long long>(bits);
}

template <class T, int W, bool S>
void expect_type() {
  static_assert(T::width == W, "result width");
  static_assert(T::is_signed == S, "result signedness");
}

template <int W1, bool S1, int W2, bool S2>
void check_pair() {
  using A = hls::int_t<W1, S1>;
  using B = hls::int_t<W2, S2>;
  namespace r = hls::rules;
  expect_type<decltype(A{} + B{}), r::plus_width(W1, S1, W2, S2), S1 || S2>();
  expect_type<decltype(A{} - B{}), r::minus_width(W1, S1, W2, S2), true>();
  expect_type<decltype(A{} * B{}), W1 + W2, S1 || S2>();
  expect_type<decltype(A{} & B{}), r::logic_width(W1, S1, W2, S2), S1 || S2>();
  expect_type<decltype(A{} < B{}), 1, false>();
  int failures = 0;
  auto check = [&](const char* what, long long a, long long b, long long got, long long want) {
    if (got != want && failures++ < 5) {
      ADD_FAILURE() << what << " on " << (S1 ? "sint<" : "uint<") << W1 << "> " << a << ", "
                    << (S2 ? "sint<" : "uint<") << W2 << "> " << b << ": got " << got << ", want " << want;
    }
  };
  for (long long a = lo_of<W1, S1>(); a <= hi_of<W1, S1>(); ++a) {
    const A x(a);
    for (long long b = lo_of<W2, S2>(); b <= hi_of<W2, S2>(); ++b) {
      const B y(b);
      check("+", a, b, value_of(x + y), a + b);
      check("-", a, b, value_of(x - y), a - b);
      check("*", a, b, value_of(x * y), a * b);
      check("&", a, b, value_of(x & y), a & b);
      check("|", a, b, value_of(x | y), a | b);
      check("^", a, b, value_of(x ^ y), a ^ b);
      check("==", a, b, value_of(x == y), a == b);
      check("!=", a, b, value_of(x != y), a != b);
      check("<", a, b, value_of(x < y), a < b);
      check("<=", a, b, value_of(x <= y), a <= b);
      check(">", a, b, value_of(x > y), a > b);
      check(">=", a, b, value_of(x >= y), a >= b);
      check("select(1)", a, b, value_of(hls::select(hls::uint<1>(1), x, y)), a);
      check("select(0)", a, b, value_of(hls::select(hls::uint<1>(0), x, y)), b);
      const long long bits_a = a & ((1LL << W1) - 1), bits_b = b & ((1LL << W2) - 1);
      check("cat", a, b, value_of(hls::cat(x, y)), (bits_a << W2) | bits_b);
      if constexpr (!S2) {
        const long long shifted_left = b >= W1 ? 0 : wrapped<W1, S1>(a * (1LL << b));
        const long long shifted_right = b >= W1 ? (a < 0 ? -1 : 0) : (a >> b);
        check("<< var", a, b, value_of(x << y), shifted_left);
        check(">> var", a, b, value_of(x >> y), shifted_right);
      }
    }
    // Unary operators, constant shifts, slices, reductions and explicit resizes of x.
    check("-x", a, 0, value_of(-x), -a);
    check("~x", a, 0, value_of(~x), wrapped<W1, S1>(~a));
    for (int k = 0; k <= W1 + 1; ++k) {
      check("<< k", a, k, value_of(x << k), k >= W1 ? 0 : wrapped<W1, S1>(a * (1LL << k)));
      check(">> k", a, k, value_of(x >> k), k >= W1 ? (a < 0 ? -1 : 0) : (a >> k));
    }
    const long long bits_a = a & ((1LL << W1) - 1);
    check("bits<hi,0>", a, 0, value_of(hls::bits<W1 - 1, 0>(x)), bits_a);
    check("bit<msb>", a, 0, value_of(hls::bit<W1 - 1>(x)), (bits_a >> (W1 - 1)) & 1);
    check("and_reduce", a, 0, value_of(hls::and_reduce(x)), bits_a == (1LL << W1) - 1);
    check("or_reduce", a, 0, value_of(hls::or_reduce(x)), bits_a != 0);
    check("xor_reduce", a, 0, value_of(hls::xor_reduce(x)), __builtin_popcountll(bits_a) & 1);
    check("wrap<sint<3>>", a, 0, value_of(hls::wrap<hls::sint<3>>(x)), wrapped<3, true>(a));
    check("wrap<uint<3>>", a, 0, value_of(hls::wrap<hls::uint<3>>(x)), wrapped<3, false>(a));
    check("saturate<sint<3>>", a, 0, value_of(hls::saturate<hls::sint<3>>(x)), std::clamp(a, -4LL, 3LL));
    check("saturate<uint<3>>", a, 0, value_of(hls::saturate<hls::uint<3>>(x)), std::clamp(a, 0LL, 7LL));
    check("as_signed", a, 0, value_of(hls::as_signed(x)), wrapped<W1, true>(a));
    check("as_unsigned", a, 0, value_of(hls::as_unsigned(x)), bits_a);
  }
  EXPECT_EQ(failures, 0);
}

template <int W1, bool S1, bool S2, int... W2>
void check_row(std::integer_sequence<int, W2...>) {
  (check_pair<W1, S1, W2 + 1, S2>(), ...);
}

template <bool S1, int... W1>
void check_all(std::integer_sequence<int, W1...>) {
  (check_row<W1 + 1, S1, false>(std::make_integer_sequence<int, 8>{}), ...);
  (check_row<W1 + 1, S1, true>(std::make_integer_sequence<int, 8>{}), ...);
}

}  // namespace tailor::test
