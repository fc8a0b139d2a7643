// A shading unit of a user's own: a false-colour thermal palette, the infrared fill's 14-bit heat counts to RGB565.
//
// Black through blue, magenta, red and yellow to white, piecewise-linear between knots. Each
// channel of a segment is its colour at the segment's first count plus a slope times the
// counts since (16 fraction bits, rounded and saturated to the channel's bits); the slopes
// follow from the knots at compile time. One pipeline stage: the segment and its ramps, then
// the three products. `ir_thermal` is the infrared configuration with these pixels; its one
// registration is in examples/CMakeLists.txt (docs/raster.md, "Writing a shading unit of your own").
#pragma once

#include <array>
#include <cstdlib>
#include <string>

#include "hls/hls.hpp"
#include "raster/config.hpp"

namespace tailor::examples {

struct thermal_palette {
  using format = raster::rgb565;
  static constexpr int count_bits = 14;
  static constexpr int stages = 1;
  static std::string name() { return "thermal_palette"; }

  // A count and its colour in the format's units (red and blue 0..31, green 0..63). The knots
  // sit where the fly-by's counts are: sky about 900, terrain 3200 to 3500, heat sources up
  // to 12000, so that the terrain spans blue to red and the sources yellow to white.
  struct knot {
    int count, red, green, blue;
  };
  static constexpr std::array<knot, 6> knots{{
      {0, 0, 0, 0},         // black
      {3072, 0, 0, 31},     // blue
      {3328, 31, 0, 31},    // magenta
      {3584, 31, 0, 0},     // red
      {4608, 31, 63, 0},    // yellow
      {16383, 31, 63, 31},  // white
  }};
  static constexpr int segments = static_cast<int>(knots.size()) - 1;
  static constexpr int slope_frac = 16;
  static constexpr int slope_bits = 18;  // signed: a rise of 63 over 256 counts needs 15

  // Channel c's slope over segment s, per count, rounded to nearest.
  static constexpr long long slope(int s, int knot::*c) {
    const auto& a = knots[static_cast<std::size_t>(s)];
    const auto& b = knots[static_cast<std::size_t>(s) + 1];
    const long long rise = static_cast<long long>(b.*c - a.*c) << slope_frac;
    const long long run = b.count - a.count;
    return (rise >= 0 ? rise + run / 2 : rise - run / 2) / run;
  }
  // The knots rise from count 0 to the largest, and each slope fits slope_bits.
  static constexpr bool knots_fit() {
    for (int s = 0; s < segments; ++s) {
      if (knots[static_cast<std::size_t>(s)].count >= knots[static_cast<std::size_t>(s) + 1].count) return false;
      for (auto c : {&knot::red, &knot::green, &knot::blue}) {
        if (slope(s, c) >= (1LL << (slope_bits - 1)) || slope(s, c) < -(1LL << (slope_bits - 1))) return false;
      }
    }
    return knots.front().count == 0 && knots.back().count == (1 << count_bits) - 1;
  }

  template <class D, class Stage>
  static raster::pixel<format, D> pixel_of(const hls::uint<count_bits, D>& heat, Stage&& stage) {
    using namespace hls::literals;
    using segment_index = hls::uint<hls::clog2(segments), D>;
    // The segment: how many knots after the first the count has reached.
    segment_index segment = 0_c;
    for (int s = 1; s < segments; ++s) {
      hls::when(heat >= hls::uint<count_bits, D>(knots[static_cast<std::size_t>(s)].count),
                [&] { segment = segment_index(s); });
    }
    hls::name(segment, "segment");
    const auto start = hls::element(table<hls::uint<count_bits, D>>([](int s) { return knots[static_cast<std::size_t>(s)].count; }), segment);
    const auto along = hls::name(hls::wrap<hls::uint<count_bits>>(heat - start), "along");
    const auto red = ramp_of<5, D>(segment, &knot::red, "red");
    const auto green = ramp_of<6, D>(segment, &knot::green, "green");
    const auto blue = ramp_of<5, D>(segment, &knot::blue, "blue");
    stage();
    raster::pixel<format, D> p;
    p.r = channel(red, along, "red");
    p.g = channel(green, along, "green");
    p.b = channel(blue, along, "blue");
    return p;
  }

 private:
  // A channel over the count's segment: its value at the segment's first count, its slope.
  template <int Bits, class D>
  struct ramp {
    hls::uint<Bits, D> from;
    hls::sint<slope_bits, D> slope;
  };

  template <class T, class F>
  static std::array<T, segments> table(F&& value) {
    std::array<T, segments> t;
    for (int s = 0; s < segments; ++s) t[static_cast<std::size_t>(s)] = T(value(s));
    return t;
  }

  template <int Bits, class D, class Index>
  static ramp<Bits, D> ramp_of(const Index& segment, int knot::*c, const char* name) {
    ramp<Bits, D> r;
    r.from = hls::name(hls::element(table<hls::uint<Bits, D>>([&](int s) { return knots[static_cast<std::size_t>(s)].*c; }), segment),
                       name, "_from");
    r.slope = hls::name(hls::element(table<hls::sint<slope_bits, D>>([&](int s) { return slope(s, c); }), segment), name,
                        "_slope");
    return r;
  }

  // from + slope * along, rounded to the channel's units and clamped to its range.
  template <int Bits, class D, class Along>
  static hls::uint<Bits, D> channel(const ramp<Bits, D>& r, const Along& along, const char* name) {
    const auto fixed = hls::name((hls::uint<Bits + slope_frac, D>(r.from) << slope_frac) + r.slope * along, name, "_fixed");
    return hls::name(raster::channel_from_fixed<Bits, slope_frac>(fixed), name);
  }
};

static_assert(thermal_palette::knots_fit(), "thermal_palette: knots from count 0 to 16383, rising, each slope in slope_bits");

// The infrared configuration with the palette's pixels: 128x128 RGB565, two a bank word as grey14.
inline constexpr raster::configuration ir_thermal_spec = [] {
  raster::configuration k = raster::ir_spec;
  k.name = "ir_thermal";
  k.pixel = raster::rgb565_pixels;
  return k;
}();
struct ir_thermal_config : raster::configured<ir_thermal_spec, thermal_palette> {};

}  // namespace tailor::examples
