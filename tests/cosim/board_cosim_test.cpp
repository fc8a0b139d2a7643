// The board blocks in three views (cycle model, netlist interpreter, Verilated RTL): random
// line noise, and a directed session of link commands (write, status, the sensor stage,
// swap at vertical blank, read-back, bad input) at 4 clocks a bit.
#include <gtest/gtest.h>

#include "Vdisplay_board_c4_adapter.hpp"
#include "Vuart_rx_c4_adapter.hpp"
#include "board/display_board.hpp"
#include "host/fill_commands.hpp"
#include "host/link.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"
#include "tb/uart_line.hpp"

namespace {

using tailor::tb::block_cosim;
using tailor::tb::rtl_view;
namespace link = tailor::host::link;

// The line levels of a byte stream, cycle by cycle, starting after `quiet` idle cycles.
std::vector<bool> line_levels(const link::bytes& bytes, int cycles_per_bit, int quiet) {
  tailor::tb::uart_driver d(cycles_per_bit);
  std::vector<bool> levels(static_cast<std::size_t>(quiet), true);
  d.send(bytes);
  while (!d.idle()) levels.push_back(d.step());
  return levels;
}

tailor::tb::stimulus replay(std::vector<bool> levels) {
  return [levels = std::move(levels)](std::uint64_t t, std::vector<hls::u128>& in, const std::vector<hls::u128>&) {
    in[0] = t < levels.size() ? levels[t] : true;
  };
}

template <class D>
using display_board = tailor::board::display_board<D>;
template <class D>
using uart_rx = tailor::board::uart_rx<D>;

TEST(BoardCosim, UartReceiverOnNoiseAndBytes) {
  const auto c = block_cosim<uart_rx>(4).with_rtl<Vuart_rx_c4_adapter, rtl_view>();
  const auto noise = c.run({.cycles = 100000});
  EXPECT_TRUE(noise.passed()) << noise.report();
  link::bytes all;
  for (int b = 0; b < 256; ++b) all.push_back(static_cast<std::uint8_t>(b));
  const auto bytes = c.run({.cycles = 12000}, replay(line_levels(all, 4, 20)));
  EXPECT_TRUE(bytes.passed()) << bytes.report();
}

TEST(BoardCosim, DisplayBoardOnNoise) {
  const auto c = block_cosim<display_board>(4).with_rtl<Vdisplay_board_c4_adapter, rtl_view>();
  const auto r = c.run({.cycles = 100000});
  EXPECT_TRUE(r.passed()) << r.report();
}

TEST(BoardCosim, DisplayBoardLinkSession) {
  // Writes, a status query, a swap (answered at the next vertical blank, up to 420,000
  // cycles on), a read-back of the new front buffer, an unknown command and a write past
  // the end of the frame; then a second frame of video.
  std::vector<std::uint16_t> pixels;
  for (int i = 0; i < 200; ++i) pixels.push_back(static_cast<std::uint16_t>((i * 2654435761u) & 0x3fff));
  link::bytes session;
  auto add = [&](const link::bytes& b) { session.insert(session.end(), b.begin(), b.end()); };
  add(link::write_pixels(0, pixels));
  add(link::write_pixels(60 * 128 + 10, pixels));
  add(link::status());
  add(link::process(12345, 7, true));
  auto levels = line_levels(session, 4, 20);
  levels.resize(levels.size() + 16384 * 11 + 200, true);  // the sensor stage: 11 cycles a pixel, then 'D'
  const auto sw = line_levels(link::swap(), 4, 0);
  levels.insert(levels.end(), sw.begin(), sw.end());
  levels.resize(levels.size() + 430000, true);  // the swap waits for vertical blank, then 'K'
  link::bytes after;
  after.push_back('X');
  const auto r = link::read_pixels(60 * 128 + 10, 40);
  after.insert(after.end(), r.begin(), r.end());
  const auto w = link::write_pixels(16380, pixels);
  after.insert(after.end(), w.begin(), w.end());
  const auto more = line_levels(after, 4, 0);
  levels.insert(levels.end(), more.begin(), more.end());
  const auto c = block_cosim<display_board>(4).with_rtl<Vdisplay_board_c4_adapter, rtl_view>();
  const auto result = c.run({.cycles = levels.size() + 450000}, replay(levels));
  EXPECT_TRUE(result.passed()) << result.report();
  std::printf("display_board: %llu cycles in 3 views at %.0f cycles/s\n", static_cast<unsigned long long>(result.cycles),
              result.cycles_per_second());
}

TEST(BoardCosim, DisplayBoardFillSession) {
  // A band of frame 25's command list written to the command buffer, the serial fill on
  // it, then the upload buffer copied to the back buffer: the fill in the board core, in
  // every view.
  const auto band = tailor::host::prepare_board_frame(tailor::host::builtin_ir_flyby(), 25, 2400).batches.front();
  auto session = link::write_commands(band.words);
  const auto f = link::fill();
  session.insert(session.end(), f.begin(), f.end());
  auto levels = line_levels(session, 4, 20);
  levels.resize(levels.size() + 200000, true);  // the fill, then 'D'
  const auto p = line_levels(link::process(0, 25, false), 4, 0);
  levels.insert(levels.end(), p.begin(), p.end());
  const auto c = block_cosim<display_board>(4).with_rtl<Vdisplay_board_c4_adapter, rtl_view>();
  const auto result = c.run({.cycles = levels.size() + 16384 * 11 + 1000}, replay(levels));
  EXPECT_TRUE(result.passed()) << result.report();
  std::printf("display_board with the fill (lines %d-%d, %zu words): %llu cycles in 3 views at %.0f cycles/s\n", band.first_line,
              band.last_line, band.words.size(), static_cast<unsigned long long>(result.cycles), result.cycles_per_second());
}

}  // namespace
