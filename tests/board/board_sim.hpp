// The Verilated iCEBreaker build (glue and emitted core) with a UART line on each side and
// a DVI sink: what the board simulation tests drive.
#pragma once

#include <cstdint>
#include <vector>

#include "Vicebreaker_top.h"
#include "board/link_protocol.hpp"
#include "board/video_mode.hpp"
#include "host/link.hpp"
#include "tb/uart_line.hpp"
#include "tb/video_sink.hpp"

namespace tailor::tests {

class board_sim {
 public:
  board_sim()
      : driver(board::link_command::shipped_cycles_per_bit),
        receiver(board::link_command::shipped_cycles_per_bit),
        sink(board::video_mode::width, board::video_mode::height) {
    top.CLK = 0;
    top.RX = 1;
    top.eval();
    for (int i = 0; i < 64; ++i) cycle();  // past the power-on reset before the host talks
  }
  void cycle() {
    top.RX = driver.step();
    top.CLK = 1;
    top.eval();
    receiver.step(top.TX);
    sink.step(top.dvi_de, top.dvi_hsync, top.dvi_vsync, top.dvi_r, top.dvi_g, top.dvi_b);
    top.CLK = 0;
    top.eval();
    ++cycles;
  }
  template <class Done>
  bool run_until(Done done, std::uint64_t limit) {
    for (std::uint64_t i = 0; i < limit; ++i) {
      if (done()) return true;
      cycle();
    }
    return done();
  }
  // Sends bytes and waits for `reply_bytes` bytes of reply.
  std::vector<std::uint8_t> transact(const host::link::bytes& out, std::size_t reply_bytes) {
    const std::size_t start = receiver.bytes.size();
    driver.send(out);
    const auto limit = (out.size() + reply_bytes + 4) * 10 * board::link_command::shipped_cycles_per_bit + 2 * board::video_mode::h_total * board::video_mode::v_total;
    run_until([&] { return receiver.bytes.size() >= start + reply_bytes && driver.idle(); }, limit);
    return {receiver.bytes.begin() + static_cast<std::ptrdiff_t>(start), receiver.bytes.end()};
  }
  // The next whole frame the sink captures from now on.
  tb::captured_frame next_frame() {
    const auto seen = sink.frames.size();
    run_until([&] { return sink.frames.size() > seen + 1; }, 3ull * board::video_mode::h_total * board::video_mode::v_total);
    return sink.frames.back();
  }

  Vicebreaker_top top;
  tb::uart_driver driver;
  tb::uart_receiver receiver;
  tb::video_sink sink;
  std::uint64_t cycles = 0;
};

}  // namespace tailor::tests
