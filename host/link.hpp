// The host side of the board link (docs/board.md): command bytes for a frame upload, the
// swap, read-back and status, and their replies decoded.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tailor::host::link {

using bytes = std::vector<std::uint8_t>;

// 'W': pixels into the upload buffer from `address` (y * 128 + x).
bytes write_pixels(std::uint16_t address, std::span<const std::uint16_t> pixels);
// 'W' from the command buffer's address: words of a serial-fill command list (host/fill_commands.hpp).
bytes write_commands(std::span<const std::uint16_t> words);
// 'F': the serial fill, from the command buffer into the upload buffer; the board answers 'D'.
bytes fill();
// 'P': the upload buffer into the back buffer, through the sensor stage (noise from `seed`
// and `frame_index`) or as it is; the board answers 'D' when done.
bytes process(std::uint32_t seed, std::uint16_t frame_index, bool sensor);
// 'S': show the back buffer from the next vertical blank; the board answers 'K'.
bytes swap();
// 'R': `count` pixels of the front buffer from `address`; the board answers 2 * count bytes.
bytes read_pixels(std::uint16_t address, std::uint16_t count);
// 'Q': the board answers status_bytes bytes.
bytes status();

// A command and the reply bytes to wait for before the next one.
struct transaction {
  bytes out;
  std::size_t reply_bytes = 0;
};
// Showing a 128x128 frame: upload and process (reply 'D'), then swap (reply 'K').
std::vector<transaction> show_frame(std::span<const std::uint16_t> frame, std::uint32_t seed, std::uint16_t frame_index,
                                    bool sensor);

// Showing a frame that the board fills: each command list, written and filled (reply 'D'
// each), then process (reply 'D') and swap (reply 'K').
std::vector<transaction> show_filled_frame(const std::vector<std::vector<std::uint16_t>>& command_lists, std::uint32_t seed,
                                           std::uint16_t frame_index, bool sensor);

struct board_status {
  std::uint16_t frames_shown = 0, bad_commands = 0, dropped_pixels = 0, framing_errors = 0;
};
board_status parse_status(std::span<const std::uint8_t> reply);  // throws on a short reply
std::vector<std::uint16_t> parse_pixels(std::span<const std::uint8_t> reply);

// Seconds on the line for `n` bytes at `baud` (8N1: ten bits a byte).
inline double line_seconds(std::size_t n, double baud) { return static_cast<double>(n) * 10.0 / baud; }

}  // namespace tailor::host::link
