// The harness's view of ports: lookup by name, streams from port names, stream stimulus.
#include <gtest/gtest.h>

#include "examples/fifo.hpp"
#include "examples/mac.hpp"
#include "tb/cosim.hpp"

namespace {

using tailor::tb::port_info;
using hls::u128;

template <class D>
using fifo_16_16 = tailor::examples::fifo<16, 16, D>;

TEST(Streams, FoundFromPortNamesInBothDirections) {
  const tailor::tb::block_cosim<fifo_16_16> c;
  const auto streams = c.harness().streams();
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].name, "push");
  EXPECT_TRUE(streams[0].into_block);
  EXPECT_EQ(streams[0].valid, c.input("push_valid"));
  ASSERT_EQ(streams[0].data.size(), 1u);
  EXPECT_EQ(streams[0].data[0], c.input("push_data"));
  EXPECT_EQ(streams[0].ready, c.output("push_ready"));
  EXPECT_EQ(streams[1].name, "pop");
  EXPECT_FALSE(streams[1].into_block);
  EXPECT_EQ(streams[1].valid, c.output("pop_valid"));
  EXPECT_EQ(streams[1].ready, c.input("pop_ready"));
}

TEST(Streams, StructDataIsEveryFieldAndAStreamWithoutReadyHasNone) {
  const auto streams = tailor::tb::find_streams({{"s_valid", 1}, {"s_data_a", 4}, {"s_data_b", 4}, {"s_database", 2}, {"go", 1}},
                                                {{"t_valid", 1}, {"t_data", 8}, {"s_ready", 1}});
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].data, (std::vector<std::size_t>{1, 2}));  // not s_database
  EXPECT_EQ(streams[0].ready, 2u);
  EXPECT_FALSE(streams[1].into_block);
  EXPECT_EQ(streams[1].data, (std::vector<std::size_t>{1}));
  EXPECT_FALSE(streams[1].ready.has_value());
}

TEST(Streams, AnUnknownPortNameIsAnErrorNamingBlockAndPort) {
  const tailor::tb::block_cosim<tailor::examples::mac> c;
  try {
    (void)c.input("operands_ready");  // an output of the mac, not an input
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "block 'mac16' has no input port 'operands_ready' (its inputs: operands_valid, "
                           "operands_data_a, operands_data_b, clear)");
  }
}

TEST(Streams, RandomStimulusHoldsAWordUntilTheBlockTakesIt) {
  const std::vector<port_info> inputs{{"in_valid", 1}, {"in_data", 16}, {"out_ready", 1}};
  const std::vector<port_info> outputs{{"in_ready", 1}, {"out_valid", 1}, {"out_data", 16}};
  auto stim = tailor::tb::random_stimulus(inputs, outputs, {.seed = 3, .valid_probability = 0.5, .ready_probability = 0.5});
  std::vector<u128> in(3, 0), previous(3, 0);
  int held = 0, readies = 0;
  for (std::uint64_t t = 0; t < 2000; ++t) {
    const auto before = in;
    previous[0] = t % 3 == 0;  // the block took a word in every third cycle
    stim(t, in, previous);
    if (before[0] && !previous[0]) {
      EXPECT_EQ(in[0], 1u) << "cycle " << t;
      EXPECT_EQ(in[1], before[1]) << "cycle " << t;
      ++held;
    }
    readies += static_cast<int>(in[2]);
  }
  EXPECT_GT(held, 300);
  EXPECT_GT(readies, 800);  // out_ready, the ready of a stream out of the block, is driven
  EXPECT_LT(readies, 1200);
}

}  // namespace
