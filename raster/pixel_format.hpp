// Pixel formats as types: grey, RGB or RGBA with bits per channel, their place in a 32-bit bank word.
#pragma once

#include <array>
#include <string>
#include <tuple>

#include "hls/hls.hpp"

namespace tailor::raster {

enum class pixel_kind { grey, rgb, rgba };

// A pixel's channels are packed from the top of its data bits down, in the order of the
// name (RGB555: red 14:10, green 9:5, blue 4:0; RGBA8888: red 31:24 ... alpha 7:0, as GL's
// GL_UNSIGNED_INT_8_8_8_8 has them). A pixel owns a slot of 8, 16 or 32 bits of the word,
// the smallest that holds it, so that byte enables can write one pixel without its
// neighbours; the slot's spare bits above the data are zero. Slot k of a word is bits
// slot * k up: the pixel at the lower x is in the lower half, as the infrared fill writes.
// Channel widths are not called B0.. B3: termios.h defines B0 (the baud rate) as a macro.
template <pixel_kind Kind, int Bits0, int Bits1 = 0, int Bits2 = 0, int Bits3 = 0>
struct pixel_format {
  static constexpr pixel_kind kind = Kind;
  static constexpr int channels = Kind == pixel_kind::grey ? 1 : Kind == pixel_kind::rgb ? 3 : 4;
  static constexpr std::array<int, 4> channel_bits{Bits0, Bits1, Bits2, Bits3};

  static_assert(Bits0 >= 1 && (channels < 2 || Bits1 >= 1) && (channels < 3 || Bits2 >= 1) && (channels < 4 || Bits3 >= 1),
                "pixel_format: every channel of the format needs at least one bit");
  static_assert((channels >= 2 || Bits1 == 0) && (channels >= 3 || Bits2 == 0) && (channels >= 4 || Bits3 == 0),
                "pixel_format: a channel the kind does not have (grey has one, RGB three, RGBA four) must be 0 bits");
  static constexpr int data_bits = Bits0 + Bits1 + Bits2 + Bits3;
  static_assert(data_bits <= 32, "pixel_format: more than 32 bits a pixel does not fit a 32-bit bank word");

  static constexpr int slot_bits = data_bits <= 8 ? 8 : data_bits <= 16 ? 16 : 32;
  static constexpr int pad_bits = slot_bits - data_bits;
  static constexpr int pixels_per_word = 32 / slot_bits;
  static constexpr int bytes_per_pixel = slot_bits / 8;

  // Bit position of channel c's lowest bit within the pixel's slot.
  static constexpr int position(int c) {
    int p = 0;
    for (int k = c + 1; k < channels; ++k) p += channel_bits[static_cast<std::size_t>(k)];
    return p;
  }

  static std::string name() {
    const char* prefix = Kind == pixel_kind::grey ? "grey" : Kind == pixel_kind::rgb ? "rgb" : "rgba";
    bool wide = false;
    for (int c = 0; c < channels; ++c) wide = wide || channel_bits[static_cast<std::size_t>(c)] >= 10;
    std::string s = prefix;
    for (int c = 0; c < channels; ++c) {
      if (wide && c > 0) s += "_";  // rgb10_10_10, not rgb101010
      s += std::to_string(channel_bits[static_cast<std::size_t>(c)]);
    }
    return s;
  }
};

template <int N>
using grey_format = pixel_format<pixel_kind::grey, N>;
template <int R, int G, int B>
using rgb_format = pixel_format<pixel_kind::rgb, R, G, B>;
template <int R, int G, int B, int A>
using rgba_format = pixel_format<pixel_kind::rgba, R, G, B, A>;

using grey14 = grey_format<14>;
using rgb555 = rgb_format<5, 5, 5>;
using rgb565 = rgb_format<5, 6, 5>;
using rgba8888 = rgba_format<8, 8, 8, 8>;

// One pixel's channels at the format's widths, named for the ports (`grey`, `r`, `g` ...).
// hls_fields() gives them in the format's order, most significant first.
template <class F, class D>
struct pixel;

template <int N, class D>
struct pixel<pixel_format<pixel_kind::grey, N>, D> {
  hls::uint<N, D> grey;
  HLS_FIELDS(grey)
};

template <int R, int G, int B, class D>
struct pixel<pixel_format<pixel_kind::rgb, R, G, B>, D> {
  hls::uint<R, D> r;
  hls::uint<G, D> g;
  hls::uint<B, D> b;
  HLS_FIELDS(r, g, b)
};

template <int R, int G, int B, int A, class D>
struct pixel<pixel_format<pixel_kind::rgba, R, G, B, A>, D> {
  hls::uint<R, D> r;
  hls::uint<G, D> g;
  hls::uint<B, D> b;
  hls::uint<A, D> a;
  HLS_FIELDS(r, g, b, a)
};

}  // namespace tailor::raster
