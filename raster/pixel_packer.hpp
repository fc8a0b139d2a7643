// Pixels to bank words and back, for any pixel format: channel conversion, pack with byte enables, unpack.
#pragma once

#include <array>
#include <cstdint>
#include <tuple>
#include <utility>

#include "raster/pixel_format.hpp"

namespace tailor::raster {

using namespace hls::literals;

// An interpolated colour channel to the format's width: `value` is a fixed-point number with
// Frac fraction bits in channel units (0 .. 2^Bits - 1, as the planes carry intensity),
// rounded to nearest (ties up) and saturated, so overshoot past a vertex's colour and the
// negative undershoot of an extrapolated edge pixel clamp instead of wrapping. A value of
// an hls::sfixed type has its own fraction bits besides these (a plane value: F below an
// attribute whose unit is 2^-Frac channel).
template <int Bits, int Frac, class T>
auto channel_from_fixed(const T& value) {
  static_assert(Frac >= 0, "channel_from_fixed: the fraction bits cannot be negative");
  if constexpr (hls::is_fixed<T>::value) {
    return channel_from_fixed<Bits, Frac + T::frac_bits>(hls::raw(value));
  } else if constexpr (Frac == 0) {
    return hls::saturate<hls::uint<Bits, typename T::domain>>(value);
  } else {
    return hls::saturate<hls::uint<Bits, typename T::domain>>((value + hls::constant<(1LL << (Frac - 1))>{}) >> Frac);
  }
}

// A bank word's pixels in slot order (slot 0 lowest) and the coverage of each.
template <class F, class D>
using word_pixels = std::array<pixel<F, D>, F::pixels_per_word>;

template <class F, int N, class D>
struct packed_pixels {
  static_assert(N >= 1 && N % F::pixels_per_word == 0, "pack: the pixels must fill whole bank words");
  static constexpr int words = N / F::pixels_per_word;
  std::array<hls::uint<32, D>, words> word;
  std::array<hls::uint<4, D>, words> byte_enable;
  HLS_FIELDS(word, byte_enable)
};

namespace detail {

// One flat concatenation of every part (each slot's spare bits, then its channels), slot
// pixels_per_word - 1 first. A single cat is what the infrared fill wrote by hand, so the fill
// calling pack_word() keeps its netlist, and Verilog, unchanged.
template <class T>
auto cat_of(const T& parts) {
  if constexpr (std::tuple_size_v<T> == 1) {
    return hls::as_unsigned(std::get<0>(parts));
  } else {
    return std::apply([](const auto&... p) { return hls::cat(p...); }, parts);
  }
}

template <class F, class D>
auto slot_parts(const pixel<F, D>& p) {
  if constexpr (F::pad_bits == 0) {
    return p.hls_fields();
  } else {
    return std::tuple_cat(std::make_tuple(hls::uint<F::pad_bits, D>(0_c)), p.hls_fields());
  }
}

template <class F, class D, std::size_t... K>
auto word_parts(const word_pixels<F, D>& px, std::index_sequence<K...>) {
  constexpr std::size_t last = F::pixels_per_word - 1;
  return std::tuple_cat(slot_parts(px[last - K])...);
}

template <class F, class D, std::size_t... K>
auto enable_parts(const std::array<hls::uint<1, D>, F::pixels_per_word>& covered, std::index_sequence<K...>) {
  constexpr std::size_t last = F::pixels_per_word - 1;
  constexpr int bytes = F::bytes_per_pixel;
  // Each slot's bytes, repeated from the pixel's coverage bit, slot pixels_per_word - 1 first.
  auto bytes_of = [&](std::size_t slot) {
    return [&]<std::size_t... B>(std::index_sequence<B...>) { return std::make_tuple(((void)B, covered[slot])...); }(
        std::make_index_sequence<bytes>{});
  };
  return std::tuple_cat(bytes_of(last - K)...);
}

}  // namespace detail

// The word holding a bank word's pixels (slot 0 in the lowest bits, spare bits zero).
template <class F, class D>
hls::uint<32, D> pack_word(const word_pixels<F, D>& px) {
  return detail::cat_of(detail::word_parts<F, D>(px, std::make_index_sequence<F::pixels_per_word>{}));
}

// The byte enables of a word: a slot's bytes are written where its pixel is covered.
template <class F, class D>
hls::uint<4, D> byte_enables(const std::array<hls::uint<1, D>, F::pixels_per_word>& covered) {
  return detail::cat_of(detail::enable_parts<F, D>(covered, std::make_index_sequence<F::pixels_per_word>{}));
}

// N pixels in x order (pixel i in word i / pixels_per_word, slot i % pixels_per_word), with
// their coverage: the words and byte enables a fill writes.
template <class F, int N, class D>
packed_pixels<F, N, D> pack(const std::array<pixel<F, D>, N>& px, const std::array<hls::uint<1, D>, N>& covered) {
  constexpr int P = F::pixels_per_word;
  packed_pixels<F, N, D> out;
  for (int w = 0; w < packed_pixels<F, N, D>::words; ++w) {
    word_pixels<F, D> slots;
    std::array<hls::uint<1, D>, P> cover;
    for (int k = 0; k < P; ++k) {
      slots[static_cast<std::size_t>(k)] = px[static_cast<std::size_t>(w * P + k)];
      cover[static_cast<std::size_t>(k)] = covered[static_cast<std::size_t>(w * P + k)];
    }
    out.word[static_cast<std::size_t>(w)] = pack_word<F>(slots);
    out.byte_enable[static_cast<std::size_t>(w)] = byte_enables<F>(cover);
  }
  return out;
}

// A word's pixels, slot 0 first: the inverse of pack_word (the spare bits are ignored). The
// host reads a frame back with it, and the tests check the fill's words with it.
template <class F, class D>
word_pixels<F, D> unpack_word(const hls::uint<32, D>& word) {
  word_pixels<F, D> out;
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    (
        [&] {
          constexpr int slot_low = static_cast<int>(K) * F::slot_bits;
          auto& p = out[K];
          [&]<std::size_t... C>(std::index_sequence<C...>) {
            ((std::get<C>(p.hls_fields()) = hls::bits<slot_low + F::position(C) + F::channel_bits[C] - 1,
                                                       slot_low + F::position(C)>(word)),
             ...);
          }(std::make_index_sequence<F::channels>{});
        }(),
        ...);
  }(std::make_index_sequence<F::pixels_per_word>{});
  return out;
}

// Host side: a word as the board returns it.
template <class F>
word_pixels<F, hls::value_domain> unpack_word(std::uint32_t word) {
  return unpack_word<F>(hls::uint<32, hls::value_domain>(word));
}

}  // namespace tailor::raster
