// The host side of the board link (docs/board.md): command bytes for a frame upload, the
// swap, read-back and status, and their replies decoded.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tailor::host::link {

using bytes = std::vector<std::uint8_t>;

// 'W': pixels into the back buffer from `address` (y * 128 + x).
bytes write_pixels(std::uint16_t address, std::span<const std::uint16_t> pixels);
// 'S': show the back buffer from the next vertical blank; the board answers 'K'.
bytes swap();
// 'R': `count` pixels of the front buffer from `address`; the board answers 2 * count bytes.
bytes read_pixels(std::uint16_t address, std::uint16_t count);
// 'Q': the board answers status_bytes bytes.
bytes status();

// A whole 128x128 frame into the back buffer, then the swap.
bytes frame_upload(std::span<const std::uint16_t> frame);

struct board_status {
  std::uint16_t frames_shown = 0, bad_commands = 0, dropped_pixels = 0, framing_errors = 0;
};
board_status parse_status(std::span<const std::uint8_t> reply);  // throws on a short reply
std::vector<std::uint16_t> parse_pixels(std::span<const std::uint8_t> reply);

// Seconds on the line for `n` bytes at `baud` (8N1: ten bits a byte).
inline double line_seconds(std::size_t n, double baud) { return static_cast<double>(n) * 10.0 / baud; }

}  // namespace tailor::host::link
