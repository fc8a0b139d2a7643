// The Verilated iCEBreaker build (glue and emitted core) with a UART line on each side and
// a DVI sink, and what its display must show: what the board simulation tests drive.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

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

// What the display must show: the frame scaled to the 480x480 window, grey14 to RGB444.
inline std::vector<std::uint16_t> scaled_up(const std::vector<std::uint16_t>& frame) {
  std::vector<std::uint16_t> out(static_cast<std::size_t>(board::video_mode::width) * board::video_mode::height, 0);
  for (int y = 0; y < board::video_mode::height; ++y) {
    for (int x = board::video_mode::left; x < board::video_mode::left + board::video_mode::window; ++x) {
      const int sx = (x - board::video_mode::left) * board::video_mode::frame_side / board::video_mode::window;
      const int sy = y * board::video_mode::frame_side / board::video_mode::window;
      const int g = frame[static_cast<std::size_t>(sy) * board::video_mode::frame_side + static_cast<std::size_t>(sx)] >> 10;
      out[static_cast<std::size_t>(y) * board::video_mode::width + static_cast<std::size_t>(x)] = static_cast<std::uint16_t>((g << 8) | (g << 4) | g);
    }
  }
  return out;
}

// Pixels that differ, and the first one.
inline std::pair<long, std::string> differences(const std::vector<std::uint16_t>& got, const std::vector<std::uint16_t>& want) {
  long n = 0;
  std::string first;
  for (std::size_t i = 0; i < want.size(); ++i) {
    if (i >= got.size() || got[i] != want[i]) {
      if (n++ == 0) {
        first = fmt::format("first at x={} y={}: got {:03x}, expected {:03x}", i % board::video_mode::width, i / board::video_mode::width,
                            i < got.size() ? got[i] : 0, want[i]);
      }
    }
  }
  return {n, first};
}

}  // namespace tailor::tests
