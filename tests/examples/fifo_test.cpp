// The FIFO against a std::deque, with random pushes and pops and back-pressure.
#include <gtest/gtest.h>

#include <deque>
#include <random>

#include "examples/fifo.hpp"

namespace {
using hls::uint;
template <class D>
using small_fifo = tailor::examples::fifo<16, 16, D>;
}  // namespace

TEST(Fifo, BehavesAsAQueue) {
  small_fifo<hls::value_domain> f;
  std::deque<int> model;
  std::mt19937 rng(3);
  int pushed = 0, popped = 0, full_seen = 0;
  for (int t = 0; t < 100000; ++t) {
    const bool want_push = rng() % 100 < (t / 5000 % 2 ? 70 : 30);  // alternate filling and draining
    const bool want_pop = rng() % 100 < 50;
    const int value = static_cast<int>(rng() % 65536);
    f.push.valid = hls::uint<1>(want_push);
    f.push.data = hls::uint<16>(value);
    f.pop.ready = hls::uint<1>(want_pop);
    f.tick();
    const bool push = want_push && f.push.ready.to_uint64();
    const bool pop = want_pop && f.pop.valid.to_uint64();
    if (pop) {
      ASSERT_FALSE(model.empty());
      EXPECT_EQ(static_cast<int>(f.pop.data.to_uint64()), model.front());
      model.pop_front();
      ++popped;
    }
    EXPECT_LE(f.count.to_uint64(), 17u);
    if (!f.push.ready.to_uint64()) ++full_seen;
    f.commit();
    if (push) {
      model.push_back(value);
      ++pushed;
    }
  }
  EXPECT_GT(popped, 10000);
  EXPECT_GT(full_seen, 100);  // it did fill up
  EXPECT_EQ(pushed - popped, static_cast<int>(model.size()));
}

TEST(Fifo, HoldsDepthPlusOneWords) {
  small_fifo<hls::value_domain> f;
  int accepted = 0;
  for (int t = 0; t < 40; ++t) {
    f.push.valid = hls::uint<1>(1);
    f.push.data = hls::uint<16>(t);
    f.pop.ready = hls::uint<1>(0);
    f.tick();
    accepted += static_cast<int>(f.push.ready.to_uint64());
    f.commit();
  }
  EXPECT_EQ(accepted, 17);
}
