// Reading the colour bank back into the caller's buffer.
#include "gl/framebuffer.hpp"

#include <GL/osmesa.h>

#include <cstring>
#include <vector>

namespace tailor::gl {

namespace {

using P = gv::pixel_format;
static_assert(P::slot_bits <= 16, "write_back: a table of every slot value");

// A bank-word slot's bits to the 8-bit channels GL reads (bit replication), for every value a
// slot can hold: built once from unpack_word, so the layout has one source.
const std::vector<std::array<std::uint8_t, 3>>& widened_slots() {
  static const auto table = [] {
    std::vector<std::array<std::uint8_t, 3>> t(std::size_t{1} << P::slot_bits);
    auto widen = [](std::uint64_t v) { return static_cast<std::uint8_t>((v << 3) | (v >> 2)); };
    for (std::uint32_t v = 0; v < t.size(); ++v) {
      const auto px = raster::unpack_word<P>(v)[0];
      t[v] = {widen(px.r.to_uint64()), widen(px.g.to_uint64()), widen(px.b.to_uint64())};
    }
    return t;
  }();
  return table;
}

// Pixel x of a row's word, widened.
const std::array<std::uint8_t, 3>& pixel_of_word(const std::vector<std::array<std::uint8_t, 3>>& widened, std::uint32_t word, int x) {
  return widened[(word >> (x % P::pixels_per_word * P::slot_bits)) & ((1u << P::slot_bits) - 1)];
}

// The words of the frame row that holds window row y (y up; the frame's rows go down).
const std::uint32_t* frame_row(const context& c, const std::vector<std::uint32_t>& frame, int y) {
  return &frame[static_cast<std::size_t>(c.height - 1 - y) * gv::width / P::pixels_per_word];
}

}  // namespace

std::array<std::uint8_t, 3> window_pixel(const context& c, const std::vector<std::uint32_t>& frame, int x, int y) {
  return pixel_of_word(widened_slots(), frame_row(c, frame, y)[x / P::pixels_per_word], x);
}

namespace {

// The frame's rows into the caller's buffer, `put` writing one pixel's bytes: the format's
// choice made once a frame, not once a pixel.
template <int Bytes, class Put>
void write_rows(const context& c, const std::vector<std::uint32_t>& frame, Put&& put) {
  const auto& widened = widened_slots();
  const int stride = c.row_length > 0 ? c.row_length : c.width;
  auto* base = static_cast<std::uint8_t*>(c.buffer);
  for (int y = 0; y < c.height; ++y) {
    const int row = c.y_up ? y : c.height - 1 - y;
    std::uint8_t* out = base + static_cast<std::size_t>(row) * stride * Bytes;
    const std::uint32_t* words = frame_row(c, frame, y);
    for (int x = 0; x < c.width; ++x, out += Bytes) {
      put(out, pixel_of_word(widened, words[x / P::pixels_per_word], x));
    }
  }
}

}  // namespace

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
    c.warn_once("OSMesaGetDepthBuffer: the " + c.board->view() + " view keeps the depth tags on chip; the buffer reads as cleared");
    return;
  }
  for (int y = 0; y < c.height; ++y) {
    std::memcpy(&c.depth_copy[static_cast<std::size_t>(y) * c.width], &rows[static_cast<std::size_t>(c.height - 1 - y) * c.width],
                2 * static_cast<std::size_t>(c.width));
  }
}

}  // namespace tailor::gl
