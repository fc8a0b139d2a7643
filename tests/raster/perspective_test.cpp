// The perspective divider against exact rational arithmetic: exhaustive at small widths, a
// dense and random sweep at the shipped width, its policies, the reciprocal's bound, the block.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "raster/perspective_divider.hpp"

namespace {

using namespace tailor::raster;
using V = hls::value_domain;
using i128 = __int128;

// The largest error seen, in ulps of u, and where; and the largest error of a wrapped
// quotient beyond its allowance (0 or less when every one keeps it).
struct error_stats {
  long double worst = 0;
  long long worst_s = 0, worst_q = 0, worst_u = 0;
  long long divisions = 0, saturated = 0, wrapped = 0, exact = 0, policy_failures = 0;
  long double worst_wrapped_excess = -1;
  std::string first_policy_failure;
};

// |u - clamp(s/q)| in ulps of u where the axis clamps, and the distance from s/q modulo 2^UW
// ulps where it repeats, from the integers S, Q and U with exact arithmetic; q = 0 must give
// the documented limit (counted as a policy failure otherwise). A repeating quotient beyond
// u's range is allowed 0.5 ulp plus r's relative error (2^-28) times |s/q|, which grows with
// the quotient rather than stopping at the range's edge.
template <class F>
void account(error_stats& st, long long s, long long q, long long u, bool repeat) {
  constexpr long long largest = (1ll << (F::uv_width - 1)) - 1, smallest = -(1ll << (F::uv_width - 1));
  ++st.divisions;
  if (q == 0) {
    const long long expected = s > 0 ? largest : s < 0 ? smallest : 0;
    if (u != expected && st.policy_failures++ == 0)
      st.first_policy_failure = "s=" + std::to_string(s) + " q=0: u=" + std::to_string(u) + ", expected " + std::to_string(expected);
    return;
  }
  // u/2^UF = (s/2^SF) / (q/2^QF): u = num / den.
  constexpr int e = F::q_frac + F::uv_frac - F::s_frac;
  const i128 num = static_cast<i128>(s) * (static_cast<i128>(1) << (e > 0 ? e : 0));
  const i128 den = static_cast<i128>(q) * (static_cast<i128>(1) << (e < 0 ? -e : 0));
  const bool beyond = num > largest * den || num < smallest * den;
  long double error = 0;
  if (beyond && !repeat) {
    ++st.saturated;
    error = std::fabs(static_cast<long double>(u - (num > 0 ? largest : smallest)));
  } else {
    // The nearest multiple of 2^UW ulps apart from u's distance: the wrapped error (0 within the range).
    const i128 period = (static_cast<i128>(1) << F::uv_width) * den;
    i128 diff = (static_cast<i128>(u) * den - num) % period;
    if (diff > period / 2) diff -= period;
    if (diff < -period / 2) diff += period;
    error = std::fabs(static_cast<long double>(diff)) / static_cast<long double>(den);
    if (diff == 0) ++st.exact;
    if (beyond) {
      ++st.wrapped;
      const long double quotient = std::fabs(static_cast<long double>(num) / static_cast<long double>(den));
      st.worst_wrapped_excess = std::max(st.worst_wrapped_excess, error - (0.5L + quotient * std::ldexp(1.0L, -28)));
      return;
    }
  }
  if (error > st.worst)
    st = error_stats{error,       s,           q,        u, st.divisions, st.saturated, st.wrapped, st.exact, st.policy_failures,
                     st.worst_wrapped_excess, st.first_policy_failure};
}

// u repeats where `repeat_u` is set (its quotient wraps), v where `repeat_v` is.
template <class F>
void divide_and_account(error_stats& st, long long s, long long t, long long q, bool repeat_u = false, bool repeat_v = false) {
  perspective_sample<F::s_width, F::q_frac, V> in;
  in.s = hls::sint<F::s_width>(s);
  in.t = hls::sint<F::s_width>(t);
  in.q = hls::uint<F::q_width>(static_cast<unsigned long long>(q));
  in.repeat_u = hls::uint<1>(repeat_u ? 1 : 0);
  in.repeat_v = hls::uint<1>(repeat_v ? 1 : 0);
  const auto out = perspective_divide<F>(in);
  account<F>(st, s, q, out.u.to_int64(), repeat_u);
  account<F>(st, t, q, out.v.to_int64(), repeat_v);
}

template <class F>
void expect_within_bound(const error_stats& st, const char* what) {
  EXPECT_EQ(st.policy_failures, 0) << st.first_policy_failure;
  EXPECT_LE(st.worst, static_cast<long double>(F::error_bound_ulps))
      << what << ": s=" << st.worst_s << " q=" << st.worst_q << " gave u=" << st.worst_u;
  EXPECT_LE(st.worst_wrapped_excess, 0.0L) << what << ": a wrapped quotient passed 0.5 ulp + |s/q| 2^-28";
  std::printf("[ measured ] %s: %lld divisions (%lld saturated, %lld wrapped, %lld exact), max error %.9Lf ulp at s=%lld q=%lld "
              "(bound 0.5 + 2^%d = %.9f ulp); wrapped: worst error less its allowance (0.5 + |s/q| 2^-28) %.9Lf ulp\n",
              what, st.divisions, st.saturated, st.wrapped, st.exact, st.worst, st.worst_s, st.worst_q, F::error_exponent,
              F::error_bound_ulps, st.worst_wrapped_excess);
}

// Every s (t the same values in reverse) against every q, zero included.
template <class F>
error_stats exhaustive() {
  error_stats st;
  constexpr long long s_min = -(1ll << (F::s_width - 1)), s_max = (1ll << (F::s_width - 1)) - 1;
  for (long long q = 0; q < (1ll << F::q_width); ++q)
    for (long long s = s_min; s <= s_max; ++s) divide_and_account<F>(st, s, s_min + s_max - s, q, (q & 1) != 0, (q & 1) == 0);
  return st;
}

// Three small formats: s and q alike (u is out of range where q < |s|/128), u with more
// fraction bits than s (a quarter of the quotients out of range), and q wider than s. The
// policy alternates with q: u repeats (wraps) on odd q and v on even q, so each s meets both.
using small_saturating = perspective_format<12, 10, 10, 12, 4>;
using small_fine = perspective_format<10, 4, 12, 14, 8>;
using small_wide_q = perspective_format<8, 7, 14, 10, 3>;

}  // namespace

TEST(Perspective, ExhaustiveAtSmallWidthsWithinTheBound) {
  const auto a = exhaustive<small_saturating>();
  expect_within_bound<small_saturating>(a, "exhaustive s12.10 / q.10 -> u12.4");
  EXPECT_GT(a.saturated, 0);
  EXPECT_GT(a.divisions - a.saturated - a.wrapped, a.divisions / 8);
  EXPECT_GT(a.wrapped, 0);
  const auto b = exhaustive<small_fine>();
  expect_within_bound<small_fine>(b, "exhaustive s10.4 / q.12 -> u14.8");
  const auto c = exhaustive<small_wide_q>();
  expect_within_bound<small_wide_q>(c, "exhaustive s8.7 / q.14 -> u10.3");
}

TEST(Perspective, SweepAtTheShippedWidthWithinTheBound) {
  using F = perspective_format_gv;
  static_assert(F::s_width == 36 && F::q_frac == 24 && F::uv_width == 24 && F::uv_frac == 12);
  constexpr long long s_max = (1ll << (F::s_width - 1)) - 1, s_min = -s_max - 1;
  constexpr long long q_top = (1ll << F::q_width) - 1;
  std::mt19937_64 rng(29);
  auto uniform = [&](long long lo, long long hi) { return std::uniform_int_distribution<long long>(lo, hi)(rng); };
  auto coin = [&] { return uniform(0, 1) == 1; };  // whether an axis repeats
  // An s whose quotient lies in u's range (|s| <= q 2^11 in these units, a few ulps past the
  // edge too), or any s at all.
  auto s_for = [&](long long q) {
    if (uniform(0, 3) == 0) return uniform(s_min, s_max);
    const long long band = std::min(s_max, q * (1ll << (F::uv_width - 1 - F::uv_frac)) + 3 * q);
    return uniform(-band, band);
  };
  error_stats st;
  // Dense in q: every q below 2^14 (the far distance, where s/q is large), and 2^16
  // consecutive q at every power of two up to 2^24 (q = 1) and below the largest.
  for (long long q = 0; q < (1ll << 14); ++q)
    for (int k = 0; k < 32; ++k) divide_and_account<F>(st, s_for(q), s_for(q), q, coin(), coin());
  for (int p = 14; p <= 25; ++p)
    for (long long q = std::max(1ll << 14, (1ll << p) - (1ll << 15)); q < std::min(q_top + 1, (1ll << p) + (1ll << 15)); ++q)
      divide_and_account<F>(st, s_for(q), s_for(q), q, coin(), coin());
  // Dense in s: 2^18 consecutive s at 0 and at the edge of u's range, for q = 1, 3/4, 1/2,
  // 2^-10 and two random ones.
  for (long long q : {1ll << 24, 3ll << 22, 1ll << 23, 1ll << 14, uniform(1, q_top), uniform(1, 1 << 16)}) {
    const long long edge = std::min(s_max - (1ll << 17), q * (1ll << 11));
    for (long long d = -(1ll << 17); d < (1ll << 17); ++d) divide_and_account<F>(st, d, edge + d, q);
  }
  // Random: q log-uniform over its 25 bits, zero included now and then.
  for (int i = 0; i < 3000000; ++i) {
    const long long q = uniform(0, q_top) >> uniform(0, F::q_width);
    divide_and_account<F>(st, s_for(q), s_for(q), q, coin(), coin());
  }
  EXPECT_GT(st.divisions, 10000000);
  EXPECT_GT(st.saturated, 0);
  EXPECT_GT(st.wrapped, 0);
  expect_within_bound<F>(st, "sweep s36.24 / q.24 -> u24.12 (perspective_divider_gv)");
}

TEST(Perspective, PoliciesAndExactQuotients) {
  using F = perspective_format_gv;
  static_assert(F::uv_width == 24 && F::uv_frac == 12);
  constexpr long long largest = (1 << 23) - 1, smallest = -(1 << 23);
  constexpr long long texel = 1ll << F::uv_frac;  // 1.0 in u
  auto divide = [](long long s, long long t, long long q, bool repeat_u = false, bool repeat_v = false) {
    perspective_sample<F::s_width, F::q_frac, V> in;
    in.s = hls::sint<F::s_width>(s);
    in.t = hls::sint<F::s_width>(t);
    in.q = hls::uint<F::q_width>(static_cast<unsigned long long>(q));
    in.repeat_u = hls::uint<1>(repeat_u ? 1 : 0);
    in.repeat_v = hls::uint<1>(repeat_v ? 1 : 0);
    const auto out = perspective_divide<F>(in);
    return std::pair<long long, long long>{out.u.to_int64(), out.v.to_int64()};
  };
  constexpr long long one = 1ll << 24;  // 1.0 in s and in q
  // q = 0: the limit of s's sign, 0 for s = 0.
  EXPECT_EQ(divide(5, -5, 0), std::pair(largest, smallest));
  EXPECT_EQ(divide(0, (1ll << 35) - 1, 0), std::pair(0ll, largest));
  // Out of range saturates: 2048 texels and more, either sign; the smallest q.
  EXPECT_EQ(divide(1500 * one, -1500 * one, one / 2), std::pair(largest, smallest));
  EXPECT_EQ(divide(1, -1, 1), std::pair(texel, -texel));  // 2^-24 / 2^-24 = 1 texel, in range
  EXPECT_EQ(divide(2048, -2048, 1), std::pair(largest, smallest));
  // Where an axis repeats, out of range wraps modulo 4096 texels (its low 24 bits): 3000
  // texels is -1096, -5000.25 is -904.25; the other axis still saturates. q = 0 keeps the limit.
  EXPECT_EQ(divide(1500 * one, -1500 * one, one / 2, true, false), std::pair(-1096 * texel, smallest));
  EXPECT_EQ(divide(1500 * one, -(1250 * one + one / 16), one / 4, false, true), std::pair(largest, -904 * texel - texel / 4));
  EXPECT_EQ(divide(5, -5, 0, true, true), std::pair(largest, smallest));
  // Exact quotients come out exact: q = 1, 1/2, 3/4, and the largest q (just below 2).
  EXPECT_EQ(divide(3 * one + one / 4, -one / 256, one), std::pair(3 * texel + texel / 4, -texel / 256));
  EXPECT_EQ(divide(-3 * one / 2, 1000 * one, one / 2), std::pair(-3 * texel, 2000 * texel));
  EXPECT_EQ(divide(3 * one / 8, 300 * one, 3 * one / 4), std::pair(texel / 2, 400 * texel));
  EXPECT_EQ(divide(2 * one - 1, -(2 * one - 1), 2 * one - 1), std::pair(texel, -texel));
  // Rounding to nearest: 2/3 texel is 2730.67 ulp, 4/3 is 5461.33. A tie (1/8192 texel is
  // 1/2 ulp) goes either way: the reciprocal of 1 is 1 - 2^-30, so here it goes toward 0.
  EXPECT_EQ(divide(one, 2 * one, 3 * one / 2), std::pair(2731ll, 5461ll));
  EXPECT_EQ(divide(-one / 8192, one / 8192, one), std::pair(0ll, 0ll));
}

TEST(Perspective, ReciprocalOfEveryMantissaWithin2ToMinus28) {
  // Every m the shipped q can give (its 25 bits normalised: m's low 4 bits are zero), and
  // every 16th of the rest shifted by one, so each low bit is set somewhere.
  auto product = [](const auto& a, const auto& b) { return a * b; };
  long double worst_low = 0, worst_high = 0;
  long long count = 0;
  for (long long k = 0; k < (1ll << 24); ++k) {
    for (long long low : {0ll, k & 15}) {
      const long long m = (1ll << 28) + 16 * k + low;
      const hls::uint<29> mm(static_cast<unsigned long long>(m));
      auto r = detail::reciprocal_estimate(mm, product);
      for (int i = 0; i < 3; ++i) r = detail::newton_refine(r, detail::newton_factor(mm, r, product), product);
      // delta = 1 - r m / 2^58
      const long double delta = 1.0L - static_cast<long double>(static_cast<i128>(r.to_int64()) * m) / std::ldexp(1.0L, 58);
      worst_low = std::min(worst_low, delta);
      worst_high = std::max(worst_high, delta);
      ++count;
    }
  }
  EXPECT_LT(std::fabs(worst_low), std::ldexp(1.0L, -28));
  EXPECT_LT(worst_high, std::ldexp(1.0L, -28));
  std::printf("[ measured ] reciprocal of %lld mantissas: relative error in [%.4Le, %.4Le] (2^%.2Lf at most; bound 2^-28)\n", count,
              worst_low, worst_high, std::log2(std::max(-worst_low, worst_high)));
}

TEST(Perspective, BlockHasTheDocumentedLatencyAndStreamsTheFunctionsResults) {
  using F = perspective_format_gv;
  using sample = perspective_sample<F::s_width, F::q_frac, V>;
  perspective_divider_gv<V> unit;
  for (int c = 0; c <= perspective_divider_stages; ++c) {
    unit.tick();
    unit.commit(true);
  }
  std::mt19937_64 rng(5);
  auto random_sample = [&] {
    sample in;
    in.s = hls::sint<F::s_width>::from_bits(rng());
    in.t = hls::sint<F::s_width>::from_bits(rng());
    in.q = hls::uint<F::q_width>::from_bits(rng() >> (rng() % 40));
    in.repeat_u = hls::uint<1>(rng() & 1);
    in.repeat_v = hls::uint<1>(rng() & 1);
    return in;
  };
  // One sample alone: its result leaves `stages` cycles after it entered.
  const sample first = random_sample();
  int latency = -1;
  for (int c = 0; c < 20 && latency < 0; ++c) {
    unit.in.valid = hls::uint<1>(c == 0);
    unit.in.data = first;
    unit.out.ready = hls::uint<1>(1);
    unit.tick();
    if (c == 0) EXPECT_EQ(unit.in.ready.to_uint64(), 1u);
    if (unit.out.valid.to_uint64()) {
      latency = c;
      const texel_coords<F::uv_width, V> got = unit.out.data;
      EXPECT_EQ(hls::leaf_bits(got), hls::leaf_bits(perspective_divide<F>(first)));
    }
    unit.commit();
  }
  EXPECT_EQ(latency, perspective_divider_stages);
  // A stream with bubbles and back-pressure: every result, in order, is the function's, and
  // with ready always high one comes out each cycle.
  std::vector<sample> sent;
  std::size_t received = 0;
  long long cycles_full_rate = 0, results_full_rate = 0;
  sample offered = random_sample();
  for (int c = 0; c < 40000; ++c) {
    const bool full_rate = c >= 30000;
    unit.in.valid = hls::uint<1>(full_rate || rng() % 4 != 0);
    unit.in.data = offered;
    unit.out.ready = hls::uint<1>(full_rate || rng() % 3 != 0);
    unit.tick();
    if (unit.out.valid.to_uint64() && unit.out.ready.to_uint64()) {
      ASSERT_LT(received, sent.size());
      const texel_coords<F::uv_width, V> got = unit.out.data;
      ASSERT_EQ(hls::leaf_bits(got), hls::leaf_bits(perspective_divide<F>(sent[received]))) << "result " << received;
      ++received;
      if (full_rate && c >= 30000 + perspective_divider_stages) ++results_full_rate;
    }
    if (full_rate && c >= 30000 + perspective_divider_stages) ++cycles_full_rate;
    if (unit.in.valid.to_uint64() && unit.in.ready.to_uint64()) {
      sent.push_back(offered);
      offered = random_sample();
    }
    unit.commit();
  }
  EXPECT_GT(received, 20000u);
  EXPECT_EQ(results_full_rate, cycles_full_rate);
}
