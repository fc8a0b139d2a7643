// Reading the colour bank back into the caller's buffer.
#include "gl/framebuffer.hpp"

#include <GL/osmesa.h>

#include <cstring>
#include <vector>

namespace tailor::gl {

namespace {

// The frame row that holds window row y (y up; the frame's rows go down).
const std::uint32_t* frame_row(const context& c, const frame_words& frame, int y) { return frame.row(c.height - 1 - y); }

// The frame's rows into the caller's buffer, `rgb_of` giving a slot's colour and `put`
// writing one pixel's bytes: the formats' choices made once a frame, not once a pixel.
template <int Bytes, class RgbOf, class Put>
void write_slots(const context& c, const frame_words& frame, RgbOf&& rgb_of, Put&& put) {
  const int stride = c.row_length > 0 ? c.row_length : c.width;
  auto* base = static_cast<std::uint8_t*>(c.buffer);
  for (int y = 0; y < c.height; ++y) {
    const int row = c.y_up ? y : c.height - 1 - y;
    std::uint8_t* out = base + static_cast<std::size_t>(row) * stride * Bytes;
    const std::uint32_t* words = frame_row(c, frame, y);
    // Word by word, each word's slots from the low end: no division a pixel.
    const std::uint32_t mask = frame.slot_mask();
    for (int x = 0; x < c.width; ++words) {
      std::uint64_t word = *words;
      for (int k = 0; k < frame.pixels_per_word && x < c.width; ++k, ++x, out += Bytes, word >>= frame.slot_bits) {
        put(out, rgb_of(static_cast<std::uint32_t>(word) & mask));
      }
    }
  }
}

template <int Bytes, class Put>
void write_rows(const context& c, const frame_words& frame, Put&& put) {
  if (frame.widened != nullptr) {
    const auto& widened = *frame.widened;
    write_slots<Bytes>(c, frame, [&](std::uint32_t slot) -> const std::array<std::uint8_t, 3>& { return widened[slot]; }, put);
  } else {
    write_slots<Bytes>(c, frame, [&](std::uint32_t slot) { return frame.of_slot(slot); }, put);
  }
}

}  // namespace

std::array<std::uint8_t, 3> window_pixel(const context& c, const frame_words& frame, int x, int y) {
  return frame.pixel(frame_row(c, frame, y), x);
}

void write_back(context& c) {
  if (c.buffer == nullptr) return;
  const auto& frame = c.board->frame();
  using rgb = std::array<std::uint8_t, 3>;
  switch (c.format) {
    case OSMESA_RGBA:
      write_rows<4>(c, frame, [](std::uint8_t* out, const rgb& p) { out[0] = p[0], out[1] = p[1], out[2] = p[2], out[3] = 255; });
      break;
    case OSMESA_BGRA:
      write_rows<4>(c, frame, [](std::uint8_t* out, const rgb& p) { out[0] = p[2], out[1] = p[1], out[2] = p[0], out[3] = 255; });
      break;
    case OSMESA_RGB:
      write_rows<3>(c, frame, [](std::uint8_t* out, const rgb& p) { out[0] = p[0], out[1] = p[1], out[2] = p[2]; });
      break;
    default:
      write_rows<2>(c, frame, [](std::uint8_t* out, const rgb& p) {
        const auto v = static_cast<std::uint16_t>(((p[0] >> 3) << 11) | ((p[1] >> 2) << 5) | (p[2] >> 3));
        std::memcpy(out, &v, 2);
      });
  }
}

void read_depth(context& c) {
  std::vector<std::uint16_t> rows;
  c.depth_copy.assign(static_cast<std::size_t>(c.width) * c.height, 0xffff);
  if (!c.board->depth(c.width, c.height, rows)) {
    const auto& k = c.board->configuration();
    c.warn_once(std::string("OSMesaGetDepthBuffer: ") +
                (k.depth_buffer ? "the " + c.board->view() + " view keeps the depth tags on chip"
                                : std::string("the ") + k.name + " configuration has a span buffer, no depth buffer") +
                "; the buffer reads as cleared");
    return;
  }
  for (int y = 0; y < c.height; ++y) {
    std::memcpy(&c.depth_copy[static_cast<std::size_t>(y) * c.width], &rows[static_cast<std::size_t>(c.height - 1 - y) * c.width],
                2 * static_cast<std::size_t>(c.width));
  }
}

}  // namespace tailor::gl
