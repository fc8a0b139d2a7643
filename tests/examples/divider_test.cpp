// The pipelined divider against C++ division, with stalls, and its latency and throughput.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "examples/divider.hpp"

namespace {

using hls::uint;

template <int W, int N>
void check_divider() {
  tailor::examples::divider<W, N, hls::value_domain> d;
  std::mt19937_64 rng(W * 100 + N);
  std::deque<std::pair<std::uint64_t, std::uint64_t>> expected;
  const std::uint64_t mask = W == 64 ? ~0ULL : (1ULL << W) - 1;
  int results = 0, first_result_cycle = -1;
  for (int t = 0; t < 20000; ++t) {
    const bool valid = t < 100 || rng() % 5 != 0;
    const bool ready = t < 100 || rng() % 4 != 0;  // no stalls at first: measure throughput
    std::uint64_t n = rng() & mask, q = (rng() & mask) >> (rng() % W);
    if (rng() % 50 == 0) q = 0;
    d.in.valid = hls::uint<1>(valid);
    d.in.data.dividend = hls::uint<W>(n);
    d.in.data.divisor = hls::uint<W>(q);
    d.out.ready = hls::uint<1>(ready);
    d.tick();
    if (d.out.valid.to_uint64() && ready) {
      ASSERT_FALSE(expected.empty());
      EXPECT_EQ(d.out.data.quotient.to_uint64(), expected.front().first);
      EXPECT_EQ(d.out.data.remainder.to_uint64(), expected.front().second);
      expected.pop_front();
      if (first_result_cycle < 0) first_result_cycle = t;
      ++results;
    }
    if (valid && d.in.ready.to_uint64()) {
      // Division by zero: all-ones quotient, the dividend as remainder.
      expected.emplace_back(q ? n / q : mask, q ? n % q : n);
    }
    d.commit();
  }
  EXPECT_EQ(first_result_cycle, N);       // latency N
  EXPECT_GT(results, 9000);
}

}  // namespace

TEST(Divider, W8N8) { check_divider<8, 8>(); }
TEST(Divider, W16N4) { check_divider<16, 4>(); }
TEST(Divider, W16N1) { check_divider<16, 1>(); }
TEST(Divider, W32N16) { check_divider<32, 16>(); }

TEST(Divider, OneResultPerCycle) {
  tailor::examples::divider<16, 4, hls::value_domain> d;
  int results = 0;
  for (int t = 0; t < 104; ++t) {
    d.in.valid = hls::uint<1>(1);
    d.in.data.dividend = hls::uint<16>(1000 + t);
    d.in.data.divisor = hls::uint<16>(7);
    d.out.ready = hls::uint<1>(1);
    d.tick();
    results += static_cast<int>(d.out.valid.to_uint64());
    d.commit();
  }
  EXPECT_EQ(results, 100);
}
