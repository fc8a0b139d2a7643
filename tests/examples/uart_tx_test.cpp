// The UART transmitter against a receiver model that samples the line mid-bit.
#include <gtest/gtest.h>

#include <random>

#include "examples/uart_tx.hpp"

namespace {
using tailor::examples::uart_tx;
using hls::uint;
}  // namespace

TEST(UartTx, SendsEveryByteAsEightNOne) {
  for (int cycles_per_bit : {2, 4, 7}) {
    uart_tx<hls::value_domain> tx(cycles_per_bit);
    std::mt19937 rng(cycles_per_bit);
    std::vector<int> sent, received, line;
    int pending = -1;
    for (int t = 0; t < 20000; ++t) {
      if (pending < 0 && rng() % 3 == 0) pending = static_cast<int>(rng() % 256);
      tx.byte.valid = hls::uint<1>(pending >= 0 ? 1 : 0);
      tx.byte.data = hls::uint<8>(pending >= 0 ? pending : 0);
      tx.tick();
      line.push_back(static_cast<int>(tx.tx.to_uint64()));
      if (pending >= 0 && tx.byte.ready.to_uint64()) {
        sent.push_back(pending);
        pending = -1;
      }
      tx.commit();
    }
    // Receiver: find a falling edge, sample each bit in its middle, check the stop bit.
    for (std::size_t i = 1; i + 10 * cycles_per_bit < line.size();) {
      if (line[i - 1] == 1 && line[i] == 0) {
        int byte = 0;
        for (int b = 0; b < 8; ++b) byte |= line[i + (b + 1) * cycles_per_bit + cycles_per_bit / 2] << b;
        EXPECT_EQ(line[i + 9 * cycles_per_bit + cycles_per_bit / 2], 1) << "stop bit";
        received.push_back(byte);
        i += 10 * cycles_per_bit;
      } else {
        ++i;
      }
    }
    ASSERT_GE(sent.size(), 100u);
    sent.resize(received.size());
    EXPECT_EQ(received, sent) << "cycles_per_bit " << cycles_per_bit;
  }
}

TEST(UartTx, RejectsABadRate) { EXPECT_THROW(uart_tx<hls::value_domain>(1), std::invalid_argument); }
