// Encoding and decoding of the board link's bytes.
#include "host/link.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "board/link_protocol.hpp"

namespace tailor::host::link {

namespace cmd = board::link_command;

namespace {
void put16(bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xff));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
std::uint16_t get16(std::span<const std::uint8_t> r, std::size_t i) {
  return static_cast<std::uint16_t>(r[i] | (r[i + 1] << 8));
}
}  // namespace

bytes write_pixels(std::uint16_t address, std::span<const std::uint16_t> pixels) {
  if (pixels.size() > 0xffff) throw std::invalid_argument(fmt::format("link: {} pixels in one write, at most 65535", pixels.size()));
  bytes b{static_cast<std::uint8_t>(cmd::write)};
  put16(b, address);
  put16(b, static_cast<std::uint16_t>(pixels.size()));
  for (auto p : pixels) put16(b, p);
  return b;
}

bytes write_commands(std::span<const std::uint16_t> words) {
  if (words.size() > static_cast<std::size_t>(cmd::command_words)) {
    throw std::invalid_argument(fmt::format("link: a command list of {} words, the command buffer holds {}", words.size(), cmd::command_words));
  }
  return write_pixels(static_cast<std::uint16_t>(cmd::command_buffer), words);
}

bytes fill() { return {static_cast<std::uint8_t>(cmd::fill)}; }

bytes process(std::uint32_t seed, std::uint16_t frame_index, bool sensor) {
  bytes b{static_cast<std::uint8_t>(cmd::process)};
  put16(b, static_cast<std::uint16_t>(seed & 0xffff));
  put16(b, static_cast<std::uint16_t>(seed >> 16));
  put16(b, frame_index);
  b.push_back(static_cast<std::uint8_t>(sensor ? cmd::mode_sensor : cmd::mode_copy));
  return b;
}

bytes swap() { return {static_cast<std::uint8_t>(cmd::swap)}; }

bytes read_pixels(std::uint16_t address, std::uint16_t count) {
  bytes b{static_cast<std::uint8_t>(cmd::read)};
  put16(b, address);
  put16(b, count);
  return b;
}

bytes status() { return {static_cast<std::uint8_t>(cmd::status)}; }

std::vector<transaction> show_frame(std::span<const std::uint16_t> frame, std::uint32_t seed, std::uint16_t frame_index,
                                    bool sensor) {
  if (frame.size() != static_cast<std::size_t>(cmd::frame_pixels)) {
    throw std::invalid_argument(fmt::format("link: a frame is {} pixels, got {}", cmd::frame_pixels, frame.size()));
  }
  auto upload = write_pixels(0, frame);
  const auto p = process(seed, frame_index, sensor);
  upload.insert(upload.end(), p.begin(), p.end());
  return {{upload, 1}, {swap(), 1}};
}

std::vector<transaction> show_filled_frame(const std::vector<std::vector<std::uint16_t>>& command_lists, std::uint32_t seed,
                                           std::uint16_t frame_index, bool sensor) {
  std::vector<transaction> ts;
  for (const auto& list : command_lists) {
    auto t = write_commands(list);
    const auto f = fill();
    t.insert(t.end(), f.begin(), f.end());
    ts.push_back({std::move(t), 1});
  }
  ts.push_back({process(seed, frame_index, sensor), 1});
  ts.push_back({swap(), 1});
  return ts;
}

board_status parse_status(std::span<const std::uint8_t> reply) {
  if (reply.size() < static_cast<std::size_t>(cmd::status_bytes)) {
    throw std::runtime_error(fmt::format("link: status reply of {} bytes, expected {}", reply.size(), cmd::status_bytes));
  }
  return {get16(reply, 0), get16(reply, 2), get16(reply, 4), get16(reply, 6)};
}

std::vector<std::uint16_t> parse_pixels(std::span<const std::uint8_t> reply) {
  if (reply.size() % 2 != 0) throw std::runtime_error(fmt::format("link: read-back of {} bytes is not whole pixels", reply.size()));
  std::vector<std::uint16_t> p;
  for (std::size_t i = 0; i + 1 < reply.size(); i += 2) p.push_back(get16(reply, i));
  return p;
}

}  // namespace tailor::host::link
