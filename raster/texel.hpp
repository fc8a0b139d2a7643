// Texel formats and addressing in the texture bank: descriptors, repeat and clamp per axis,
// the texels a sample reads (nearest or the bilinear 2x2 footprint), and 8-bit channels.
//
// A texture is 2^log2_width x 2^log2_height texels (sides 1 to 1024), row after row from its
// base word. RGB555: two texels a word, texel 2k in bits 15:0 and 2k + 1 in bits 31:16, each
// x1r5g5b5 (red 14:10, green 9:5, blue 4:0, bit 15 zero). RGBA8888: one texel a word, red in
// bits 7:0, green 15:8, blue 23:16, alpha 31:24. Channels come out at 8 bits: a 5-bit channel
// c becomes (c << 3) | (c >> 2) (bit replication: 0 -> 0, 31 -> 255), RGB555's alpha is 255.
#pragma once

#include <array>

#include "hls/hls.hpp"

namespace tailor::raster {

enum class texel_format { rgb555, rgba8888 };

inline constexpr const char* format_name(texel_format f) { return f == texel_format::rgb555 ? "rgb555" : "rgba8888"; }

// Bits of one texel as stored (RGB555's spare bit 15 is not kept).
template <texel_format F>
inline constexpr int texel_bits = F == texel_format::rgb555 ? 15 : 32;

inline constexpr int max_log2_side = 10;        // sides up to 1024 texels
inline constexpr int texture_word_bits = 19;    // the bank's 512K words

template <class D>
struct texture_descriptor {
  hls::uint<texture_word_bits, D> base;  // the texture's first word in the bank
  hls::uint<4, D> log2_width;             // 0 to 10 (larger reads as 10)
  hls::uint<4, D> log2_height;
  hls::uint<1, D> clamp_u;   // 1: clamp, 0: repeat
  hls::uint<1, D> clamp_v;
  hls::uint<1, D> bilinear;  // 1: the 2x2 footprint around (u - 1/2, v - 1/2); 0: nearest
  // With clamp: 1, GL 1.1's GL_CLAMP (the coordinate clamped to [0, side], a footprint texel
  // beyond the edge the border colour, (0, 0, 0, 0)); 0, clamp to the edge texel.
  hls::uint<1, D> border_u;
  hls::uint<1, D> border_v;
  HLS_FIELDS(base, log2_width, log2_height, clamp_u, clamp_v, bilinear, border_u, border_v)
};

// A texel coordinate pair in texels, signed fixed point: I integer bits after the sign and F
// fraction bits (S10.8 at geometric-visualisation widths), as the perspective divider gives.
template <int I, int F, class D>
using texel_coordinate = hls::sfixed<1 + I + F, 1 + I, D>;

template <int I, int F, class D>
struct sample_request {
  texel_coordinate<I, F, D> u, v;
  texture_descriptor<D> texture;
  HLS_FIELDS(u, v, texture)
};

template <class D>
struct rgba8 {
  hls::uint<8, D> r, g, b, a;
  HLS_FIELDS(r, g, b, a)
};

// A texel column or row in 0 .. 1023.
template <class D>
using texel_index = hls::uint<max_log2_side, D>;

// Where a sample reads along one axis: texels i0 and i1 (i1 = i0 + 1 before addressing,
// i0 for nearest), the weight of i1 in F fraction bits (0 for nearest), and whether each is
// beyond the edge, the border colour's (GL_CLAMP only; its address is then the edge texel's).
template <int F, class D>
struct axis_footprint {
  texel_index<D> i0, i1;
  hls::uint<F, D> frac;
  hls::uint<1, D> border0, border1;
  HLS_FIELDS(i0, i1, frac, border0, border1)
};

// log2 of a side, read as at most 10.
template <class D>
hls::uint<4, D> side_log2(const hls::uint<4, D>& log2_side) {
  return hls::select(log2_side > hls::constant<max_log2_side>{}, hls::uint<4, D>(max_log2_side), log2_side);
}

// One axis (the coordinate's raw bits): floor of the coordinate (less 1/2 when bilinear), then repeat (the low bits) or
// clamp to edge (0 .. side - 1) for each of the two texels. With clamp, border and bilinear
// (GL_CLAMP, linear), the coordinate is first clamped to [0, side], and a texel beyond the
// edge is marked as the border colour's.
template <int I, int F, class D>
axis_footprint<F, D> footprint_axis(const hls::sint<1 + I + F, D>& c_in, const hls::uint<4, D>& log2_side, const hls::uint<1, D>& clamp,
                                    const hls::uint<1, D>& bilinear, const hls::uint<1, D>& border) {
  using namespace hls::literals;
  static_assert(F >= 1 && I + F + 2 > max_log2_side, "texel: at least one fraction bit and room for a 1024 side");
  using coordinate = hls::sint<1 + I + F, D>;
  const hls::uint<1, D> to_border = hls::name(clamp & border & bilinear, "to_border");
  // side texels, saturated (a 1024 side's end is one step below 1024, which the coordinate's range does not reach).
  const auto side_end = hls::name(
      hls::saturate<coordinate>(hls::uint<max_log2_side + F + 1, D>(1_c) << (side_log2(log2_side) + hls::uint<5, D>(F))), "side_end");
  const auto limited = hls::select(c_in < 0_c, coordinate(0_c), hls::select(c_in > side_end, side_end, c_in));
  const auto c = hls::name(hls::select(to_border, limited, c_in), "limited");
  const auto half = hls::select(bilinear, hls::uint<F, D>(1 << (F - 1)), hls::uint<F, D>(0));
  const auto centred = hls::name(c - half, "centred");
  const auto first = hls::name(centred >> F, "first");  // floor: the shift is arithmetic
  const auto second = hls::name(first + bilinear, "second");
  const auto last = hls::name(hls::wrap<texel_index<D>>((hls::uint<max_log2_side + 1, D>(1_c) << side_log2(log2_side)) - 1_c),
                              "last");
  auto address = [&](const auto& i, const char* name) {
    const auto repeated = hls::bits<max_log2_side - 1, 0>(i) & last;
    const auto clamped = hls::select(i < 0_c, texel_index<D>(0), hls::select(i > last, last, hls::bits<max_log2_side - 1, 0>(i)));
    return hls::name(hls::select(clamp, clamped, repeated), name);
  };
  axis_footprint<F, D> a;
  a.i0 = address(first, "i0");
  a.i1 = address(second, "i1");
  a.border0 = hls::name(to_border & (first < 0_c), "border0");
  a.border1 = hls::name(to_border & (second > last), "border1");
  a.frac = hls::name(hls::bits<F - 1, 0>(centred) & hls::select(bilinear, hls::uint<F, D>((1 << F) - 1), hls::uint<F, D>(0)),
                     "frac");
  return a;
}

template <int F, class D>
struct footprint {
  axis_footprint<F, D> x, y;
  HLS_FIELDS(x, y)
};

// Which texels of a footprint (00, 10, 01, 11) are the border colour's.
template <int F, class D>
std::array<hls::uint<1, D>, 4> border_texels(const footprint<F, D>& p) {
  return {hls::name(p.x.border0 | p.y.border0, "border_00"), hls::name(p.x.border1 | p.y.border0, "border_10"),
          hls::name(p.x.border0 | p.y.border1, "border_01"), hls::name(p.x.border1 | p.y.border1, "border_11")};
}

template <int I, int F, class D>
footprint<F, D> footprint_of(const sample_request<I, F, D>& s) {
  const auto& t = s.texture;
  footprint<F, D> p;
  {
    const hls::scope axis{"u"};
    p.x = footprint_axis<I, F>(s.u.raw_int(), t.log2_width, t.clamp_u, t.bilinear, t.border_u);
  }
  {
    const hls::scope axis{"v"};
    p.y = footprint_axis<I, F>(s.v.raw_int(), t.log2_height, t.clamp_v, t.bilinear, t.border_v);
  }
  return p;
}

// A texel's index in its texture, row after row: y * width + x (up to 2^20 - 1).
template <class D>
hls::uint<2 * max_log2_side + 1, D> texel_number(const texture_descriptor<D>& t, const texel_index<D>& x, const texel_index<D>& y) {
  return (hls::uint<2 * max_log2_side, D>(y) << side_log2(t.log2_width)) + x;
}

// The bank word holding texel number n, and (RGB555) its half.
template <texel_format Fmt, class D>
struct texel_location {
  hls::uint<texture_word_bits, D> word;
  hls::uint<1, D> half;
  HLS_FIELDS(word, half)
};

template <texel_format Fmt, class D, int N>
texel_location<Fmt, D> location_of(const texture_descriptor<D>& t, const hls::uint<N, D>& n) {
  texel_location<Fmt, D> l;
  if constexpr (Fmt == texel_format::rgb555) {
    l.word = hls::wrap<hls::uint<texture_word_bits>>(t.base + (n >> 1));
    l.half = hls::bit<0>(n);
  } else {
    l.word = hls::wrap<hls::uint<texture_word_bits>>(t.base + n);
    l.half = hls::uint<1, D>(0);
  }
  return l;
}

// The stored texel of a bank word (its half, for RGB555).
template <texel_format Fmt, class D>
hls::uint<texel_bits<Fmt>, D> texel_of_word(const hls::uint<32, D>& word, const hls::uint<1, D>& half) {
  if constexpr (Fmt == texel_format::rgb555) return hls::select(half, hls::bits<30, 16>(word), hls::bits<14, 0>(word));
  else return word;
}

// 8-bit channels of a stored texel.
template <texel_format Fmt, class D>
rgba8<D> unpack_texel(const hls::uint<texel_bits<Fmt>, D>& t) {
  rgba8<D> c;
  if constexpr (Fmt == texel_format::rgb555) {
    auto expand = [](const hls::uint<5, D>& five) { return hls::cat(five, hls::bits<4, 2>(five)); };
    c.r = expand(hls::bits<14, 10>(t));
    c.g = expand(hls::bits<9, 5>(t));
    c.b = expand(hls::bits<4, 0>(t));
    c.a = hls::uint<8, D>(255);
  } else {
    c.r = hls::bits<7, 0>(t);
    c.g = hls::bits<15, 8>(t);
    c.b = hls::bits<23, 16>(t);
    c.a = hls::bits<31, 24>(t);
  }
  return c;
}

}  // namespace tailor::raster

// The structs above in another domain (hls::rebind knows templates of a type and a domain).
namespace hls {
template <int I, int F, class D0, class D>
struct rebind<tailor::raster::sample_request<I, F, D0>, D> {
  using type = tailor::raster::sample_request<I, F, D>;
};
template <int F, class D0, class D>
struct rebind<tailor::raster::axis_footprint<F, D0>, D> {
  using type = tailor::raster::axis_footprint<F, D>;
};
template <int F, class D0, class D>
struct rebind<tailor::raster::footprint<F, D0>, D> {
  using type = tailor::raster::footprint<F, D>;
};
}  // namespace hls
