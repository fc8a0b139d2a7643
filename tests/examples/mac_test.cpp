// The multiply-accumulate against a plain 64-bit sum wrapped to 32 bits.
#include <gtest/gtest.h>

#include <random>

#include "examples/mac.hpp"

namespace {
using hls::sint;
using hls::uint;
}  // namespace

TEST(Mac, AccumulatesProductsTwoCyclesLate) {
  tailor::examples::mac<hls::value_domain> m;
  std::mt19937 rng(5);
  std::vector<long long> expected_acc;  // acc seen at each cycle
  long long sum = 0;
  std::vector<std::pair<bool, long long>> in_flight;  // product entering the pipeline each cycle
  for (int t = 0; t < 20000; ++t) {
    const bool valid = rng() % 4 != 0;
    const bool clear = rng() % 500 == 0;
    const int a = static_cast<int>(rng() % 65536) - 32768, b = static_cast<int>(rng() % 65536) - 32768;
    m.operands.valid = hls::uint<1>(valid);
    m.operands.data.a = hls::sint<16>(a);
    m.operands.data.b = hls::sint<16>(b);
    m.clear = hls::uint<1>(clear);
    m.tick();
    EXPECT_EQ(m.acc.to_int64(), static_cast<std::int32_t>(sum)) << "cycle " << t;
    EXPECT_EQ(m.operands.ready.to_uint64(), 1u);
    // The model: the product of cycle t-1 is added at the end of cycle t.
    const auto [last_valid, last_product] = in_flight.empty() ? std::pair{false, 0LL} : in_flight.back();
    if (clear) sum = 0;
    else if (last_valid) sum = static_cast<std::int32_t>(sum + last_product);
    in_flight.push_back({valid, static_cast<long long>(a) * b});
    m.commit();
  }
}
