// The sensor stage after the frame: optics blur (3x3 binomial), noise from a counter-based
// generator seeded per scene and frame, and quantisation to 14 bits.
#pragma once

#include <array>

#include "raster/config.hpp"
#include "hls/hls.hpp"

namespace tailor::raster {

// A 32-bit hash of (seed, frame, x, y): the same noise in every view and in any pixel order.
template <class D>
hls::uint<32, D> sensor_hash(const hls::uint<32, D>& seed, const hls::uint<16, D>& frame, const hls::uint<10, D>& x,
                             const hls::uint<10, D>& y) {
  auto h = hls::name(seed ^ (hls::uint<32, D>(frame) << 20) ^ (hls::uint<32, D>(y) << 10) ^ hls::uint<32, D>(x), "hash_in");
  for (int round = 0; round < 3; ++round) {
    h = h ^ (h << 13);
    h = h ^ (h >> 17);
    h = h ^ (h << 5);
    h = hls::name(h ^ hls::uint<32, D>(0x9e3779b9u), "hash_round_", round);
  }
  return h;
}

// The edge rule of the blur's window: the coordinates before, at and after p along an axis
// of `Side` pixels, where beyond the edges the border pixel repeats.
template <int Side, class T>
std::array<T, 3> sensor_neighbours(const T& p) {
  using namespace hls::literals;
  const T before = hls::select(p == 0_c, p, hls::wrap<T>(p - 1_c));
  const T after = hls::select(p == hls::constant<Side - 1>{}, p, hls::wrap<T>(p + 1_c));
  return {before, p, after};
}

// window[3 * row + column], the pixel at the centre; triangular noise of -63..63 counts.
// `cut()` marks where a pipelined implementation registers (after the sums of the corners
// and edges, after the blur).
template <class C, class D, class Cut>
hls::uint<C::pixel_bits, D> sensor_pixel(const std::array<hls::uint<C::pixel_bits, D>, 9>& w, const hls::uint<32, D>& hash,
                                         Cut&& cut) {
  using namespace hls::literals;
  const auto corners = hls::name(w[0] + w[2] + w[6] + w[8], "corners");
  const auto edges = hls::name(w[1] + w[3] + w[5] + w[7], "edges");
  cut();
  const auto blur = hls::name(
      (corners + (hls::uint<C::pixel_bits + 3, D>(edges) << 1) + (hls::uint<C::pixel_bits + 2, D>(w[4]) << 2)) >> 4, "blur");
  // Triangular noise in -63..63 counts.
  const auto noise = hls::name((hls::bits<5, 0>(hash) + hls::bits<11, 6>(hash)) - 63_c, "noise");
  cut();
  return hls::saturate<hls::uint<C::pixel_bits>>(blur + noise);
}

template <class C, class D>
hls::uint<C::pixel_bits, D> sensor_pixel(const std::array<hls::uint<C::pixel_bits, D>, 9>& w, const hls::uint<32, D>& hash) {
  return sensor_pixel<C>(w, hash, [] {});
}

}  // namespace tailor::raster
