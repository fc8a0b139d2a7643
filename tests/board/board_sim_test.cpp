// The iCEBreaker build in Verilator, board glue and emitted core together: a host model
// sends a frame's commands over the UART link, the board runs the sensor stage on it, a DVI
// sink model captures what the board shows, and every captured pixel must be the C-sim's
// frame after its sensor stage, scaled up.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "board/link_protocol.hpp"
#include "board/video_mode.hpp"
#include "host/fill_commands.hpp"
#include "host/link.hpp"
#include "host/render_frame.hpp"
#include "host/scene.hpp"
#include "raster/csim.hpp"
#include "tests/board/board_sim.hpp"

namespace {

namespace cmd = tailor::board::link_command;
namespace link = tailor::host::link;
using tailor::board::video_mode;
using tailor::tests::board_sim;
using tailor::tests::differences;
using tailor::tests::scaled_up;

// Sends the transactions of one frame; returns the replies ('D', 'K').
std::string show(board_sim& b, const std::vector<link::transaction>& ts) {
  std::string replies;
  for (const auto& t : ts) {
    const auto r = b.transact(t.out, t.reply_bytes);
    replies.append(r.begin(), r.end());
  }
  return replies;
}

TEST(BoardSim, FrameThroughTheSensorStageIsShownScaledUpAfterTheSwap) {
  const auto scene = tailor::host::builtin_ir_flyby();
  const int f = 0;
  const auto frame = tailor::host::render_frame(scene, f);
  const auto sensor = tailor::raster::csim<tailor::raster::ir_config>::sensor(frame, scene.sensor_seed, f);
  ASSERT_NE(sensor, frame);
  const auto transactions = link::show_frame(frame, scene.sensor_seed, f, true);
  std::size_t bytes = 0;
  for (const auto& t : transactions) bytes += t.out.size();
  EXPECT_EQ(bytes, static_cast<std::size_t>(cmd::frame_bytes)) << "the protocol's frame size, as the flow's report uses it";
  board_sim b;
  ASSERT_EQ(show(b, transactions), "DK") << "after " << b.cycles << " cycles";
  EXPECT_EQ(b.top.LEDG_N, 0) << "buffer 1 is shown after one swap";

  const auto shown = b.next_frame();
  ASSERT_EQ(shown.line_lengths.size(), static_cast<std::size_t>(video_mode::height));
  for (int len : shown.line_lengths) ASSERT_EQ(len, video_mode::width);
  EXPECT_EQ(b.sink.clocks_per_line, video_mode::h_total);
  EXPECT_EQ(b.sink.lines_per_frame, video_mode::v_total);
  const auto [count, first] = differences(shown.rgb, scaled_up(sensor));
  EXPECT_EQ(count, 0) << count << " captured pixels differ from the C-sim's sensor frame scaled up; " << first;

  // Read-back of the front buffer: a run across two lines, bit for bit the C-sim's 14 bits.
  const std::uint16_t at = 64 * 128 + 100;
  const auto back = link::parse_pixels(b.transact(link::read_pixels(at, 60), 120));
  ASSERT_EQ(back.size(), 60u);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], sensor[at + i]) << "pixel " << at + i;

  const auto st = link::parse_status(b.transact(link::status(), cmd::status_bytes));
  EXPECT_EQ(st.frames_shown, 1);
  EXPECT_EQ(st.bad_commands, 0);
  EXPECT_EQ(st.dropped_pixels, 0);
  EXPECT_EQ(st.framing_errors, 0);
  EXPECT_EQ(b.receiver.framing_errors, 0);
  std::printf("board sim: upload, sensor stage, swap, one captured frame, read-back and status in %llu cycles (%.2f s at 25.125 MHz)\n",
              static_cast<unsigned long long>(b.cycles), static_cast<double>(b.cycles) / cmd::board_clock_hz);
}

TEST(BoardSim, CopiedFrameIsShownAsItIs) {
  const auto frame = tailor::host::render_frame(tailor::host::builtin_ir_flyby(), 30);
  board_sim b;
  ASSERT_EQ(show(b, link::show_frame(frame, 1, 30, false)), "DK");
  const auto [count, first] = differences(b.next_frame().rgb, scaled_up(frame));
  EXPECT_EQ(count, 0) << first;
}

// A frame rendered on the board: the host runs geometry, setup and span insertion (the
// C-sim) and sends the visible spans and their triangles; the board's serial fill writes the
// upload buffer, then the sensor stage (or a copy) and the swap as for an uploaded frame.
struct fill_lists {
  std::vector<std::uint16_t> frame;
  std::vector<std::vector<std::uint16_t>> lists;
  std::size_t words = 0;
  fill_lists(int f, int capacity) {
    const auto b = tailor::host::prepare_board_frame(tailor::host::builtin_ir_flyby(), f, capacity);
    frame = b.pixels;
    lists = b.lists();
    for (const auto& l : lists) words += l.size();
  }
};

TEST(BoardSim, FrameFilledOnTheBoardIsShownAfterTheSensorStage) {
  const auto scene = tailor::host::builtin_ir_flyby();
  const int f = 0;
  const fill_lists x(f, cmd::command_words);
  ASSERT_EQ(x.lists.size(), 1u);
  const auto sensor = tailor::raster::csim<tailor::raster::ir_config>::sensor(x.frame, scene.sensor_seed, f);
  board_sim b;
  const auto ts = link::show_filled_frame(x.lists, scene.sensor_seed, f, true);
  ASSERT_EQ(show(b, ts), "DDK") << "after " << b.cycles << " cycles";
  const auto [count, first] = differences(b.next_frame().rgb, scaled_up(sensor));
  EXPECT_EQ(count, 0) << count << " captured pixels differ from the C-sim's sensor frame scaled up; " << first;
  const auto back = link::parse_pixels(b.transact(link::read_pixels(40 * 128, 256), 512));
  ASSERT_EQ(back.size(), 256u);
  for (std::size_t i = 0; i < back.size(); ++i) EXPECT_EQ(back[i], sensor[40 * 128 + i]) << "pixel " << 40 * 128 + i;
  const auto st = link::parse_status(b.transact(link::status(), cmd::status_bytes));
  EXPECT_EQ(st.bad_commands, 0);
  EXPECT_EQ(st.dropped_pixels, 0);
  // The session's length as recorded (the frame itself is the C-sim's, whose hash
  // tests/golden/ir_flyby.json records): a change that must keep behaviour, such as renaming
  // the Verilog, keeps it; one meant to change it records it again and says why.
  constexpr unsigned long long recorded_cycles = 5'555'838;
  EXPECT_EQ(b.cycles, recorded_cycles);
  std::size_t bytes = 0;
  for (const auto& t : ts) bytes += t.out.size();
  std::printf("board sim: frame %d filled on the board from %zu command words (%zu bytes on the link), sensor stage, swap: %llu cycles\n",
              f, x.words, bytes, static_cast<unsigned long long>(b.cycles));
}

TEST(BoardSim, FrameFilledInBandsIsCopiedAsItIs) {
  const fill_lists x(40, 3000);  // a small buffer: several lists, each a band of whole lines
  ASSERT_GT(x.lists.size(), 2u);
  board_sim b;
  ASSERT_EQ(show(b, link::show_filled_frame(x.lists, 1, 40, false)), std::string(x.lists.size() + 1, 'D') + "K");
  const auto [count, first] = differences(b.next_frame().rgb, scaled_up(x.frame));
  EXPECT_EQ(count, 0) << first;
}

TEST(BoardSim, ComparisonSeesOnePixel) {
  // The check above can fail: one pixel of the expected image changed is one difference.
  const std::vector<std::uint16_t> frame(cmd::frame_pixels, 5000);
  auto want = scaled_up(frame);
  const auto got = want;
  want[static_cast<std::size_t>(200) * video_mode::width + 300] ^= 1;
  EXPECT_EQ(differences(got, want).first, 1);
}

TEST(BoardSim, BadInputIsCountedAndNothingIsOverwritten) {
  board_sim b;
  // An unknown command, then a write that runs past the last pixel: 4 in, 4 dropped.
  const std::vector<std::uint16_t> pixels{11, 22, 33, 44, 55, 66, 77, 88};
  link::bytes out{static_cast<std::uint8_t>('X')};
  const auto w = link::write_pixels(cmd::frame_pixels - 4, pixels);
  out.insert(out.end(), w.begin(), w.end());
  const auto st = link::parse_status(b.transact([&] {
    auto o = out;
    const auto q = link::status();
    o.insert(o.end(), q.begin(), q.end());
    return o;
  }(), cmd::status_bytes));
  EXPECT_EQ(st.bad_commands, 1);
  EXPECT_EQ(st.dropped_pixels, 4);
  // The write went to the upload buffer: copied, swapped and shown; nothing wrapped to 0.
  ASSERT_EQ(b.transact(link::process(0, 0, false), 1).size(), 1u);
  ASSERT_EQ(b.transact(link::swap(), 1).size(), 1u);
  const auto tail = link::parse_pixels(b.transact(link::read_pixels(cmd::frame_pixels - 4, 4), 8));
  EXPECT_EQ(tail, (std::vector<std::uint16_t>{11, 22, 33, 44}));
  const auto head = link::parse_pixels(b.transact(link::read_pixels(0, 4), 8));
  EXPECT_EQ(head, (std::vector<std::uint16_t>{0, 0, 0, 0}));
  // Reads past the end return zeros and are counted too.
  const auto past = link::parse_pixels(b.transact(link::read_pixels(cmd::frame_pixels - 1, 2), 4));
  EXPECT_EQ(past[1], 0);
  EXPECT_EQ(link::parse_status(b.transact(link::status(), cmd::status_bytes)).dropped_pixels, 5);
  // A write into the command buffer that runs past its end: the 2 words beyond are dropped
  // and counted (a write never crosses from one buffer into another).
  auto tail_write = link::write_pixels(cmd::command_buffer + cmd::command_words - 2, std::vector<std::uint16_t>{1, 2, 3, 4});
  const auto q = link::status();
  tail_write.insert(tail_write.end(), q.begin(), q.end());
  EXPECT_EQ(link::parse_status(b.transact(tail_write, cmd::status_bytes)).dropped_pixels, 7);
}

}  // namespace
