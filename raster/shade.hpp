// Fill arithmetic: planes evaluated per pixel group, texel addresses, and the per-pixel
// infrared model (base radiance x texture + point-source heat, then depth cueing).
//
//   heat   = amplitude * max(0, 1 - |r|^2)                 r: offset from the heat source / radius
//   S      = min(16383, base * (texel + 1) / 256 + heat)     (texel only on textured triangles)
//   tau    = min(1, tau_far + tau_slope * q)                 q = near/w: 1/distance, linear on screen
//   pixel  = atmosphere + tau * (S - atmosphere), clamped to 0..16383
#pragma once

#include <array>
#include <string>

#include "raster/span_db.hpp"

namespace tailor::raster {

// Per-frame constants that the host loads into the rasteriser.
template <class C, class D>
struct frame_constants {
  counts<C, D> sky;             // counts of background pixels
  counts<C, D> atmosphere;      // counts that depth cueing blends towards
  hls::uint<11, D> tau_far;     // 10 fraction bits (1024 = 1)
  hls::uint<24, D> tau_slope;   // transmittance per unit q, 10 fraction bits
  HLS_FIELDS(sky, atmosphere, tau_far, tau_slope)
};

// The multiplier a datapath function uses when its caller gives none: the natural product,
// and keep() (a point where a serial unit may register a value) is the value itself. A
// serial unit passes its own schedule (products_in_turn.hpp), which routes each product
// through one shared multiplier and registers each kept value.
struct natural_product {
  template <class A, class B>
  auto operator()(const A& a, const B& b) const {
    return a * b;
  }
  template <class X>
  const X& keep(const X& x) const {
    return x;
  }
};

// The attribute's name, for the names of its values in the Verilog (u_value, lane3_rx_offset_3).
template <class C>
const char* attribute_name(int a) {
  return attributes<C>::name(a);
}

// Attribute values at one pixel (F fraction bits below each attribute's unit).
template <class C, class D>
using attribute_values = std::array<attribute_value<C, D>, attributes<C>::count>;

// One plane at pixel (x, y): a + dx x + dy y.
template <class C, class D, class Mul>
attribute_value<C, D> plane_value(const plane_eq<C, D>& plane, const hls::uint<C::x_bits, D>& x,
                                            const line_y<C, D>& y, Mul&& mul) {
  // Operations in statements of their own: a serial schedule needs them in a fixed order.
  const auto along_x = hls::name(mul(plane.dx, x), "along_x");
  const auto partial = hls::name(mul.keep(plane.a + along_x), "partial");  // one long carry chain a step
  const auto along_y = hls::name(mul(plane.dy, y), "along_y");
  return hls::name(hls::wrap<attribute_value<C>>(partial + along_y), "value");
}

// Planes at lane 0 of pixel group g on line y: a + dx (g L) + dy y (two multiplies each).
template <class C, class D, class Mul>
attribute_values<C, D> values_at_group(const std::array<plane_eq<C, D>, attributes<C>::count>& planes,
                                       const hls::uint<C::x_bits, D>& group_x, const line_y<C, D>& y, Mul&& mul) {
  attribute_values<C, D> v;
  for (int a = 0; a < attributes<C>::count; ++a) {
    const hls::scope attribute{attribute_name<C>(a)};
    v[a] = plane_value<C>(planes[a], group_x, y, mul);
  }
  return v;
}

// One attribute's value `pixels` to the right (a constant multiple: shifts and adds).
template <class C, class D>
attribute_value<C, D> value_step(const attribute_value<C, D>& value, const attribute_gradient<C, D>& dx, int pixels) {
  const auto offset = hls::name(dx * hls::uint<4, D>(pixels), "offset_", pixels);
  return hls::wrap<attribute_value<C>>(value + offset);
}

// The value in lane l, l pixels right of lane 0 (constant multiples: shifts and adds).
template <class C, class D>
attribute_values<C, D> values_in_lane(const attribute_values<C, D>& lane0,
                                      const std::array<plane_eq<C, D>, attributes<C>::count>& planes, int lane) {
  attribute_values<C, D> v;
  for (int a = 0; a < attributes<C>::count; ++a) {
    const hls::scope attribute{attribute_name<C>(a)};
    v[a] = value_step<C>(lane0[a], planes[a].dx, lane);
  }
  return v;
}

// Values one step of `pixels` to the right (a group step, or one pixel for textures).
template <class C, class D>
attribute_values<C, D> values_step(const attribute_values<C, D>& v, const std::array<plane_eq<C, D>, attributes<C>::count>& planes,
                                   int pixels) {
  attribute_values<C, D> n;
  for (int a = 0; a < attributes<C>::count; ++a) {
    const hls::scope attribute{attribute_name<C>(a)};
    n[a] = value_step<C>(v[a], planes[a].dx, pixels);
  }
  return n;
}

// Bank word and byte of the texel under a pixel (textures repeat; four texels a word).
template <class C, class D>
struct texel_address {
  hls::uint<20, D> word;
  hls::uint<2, D> byte;
  HLS_FIELDS(word, byte)
};

template <class C, class D>
texel_address<C, D> texel_of(const attribute_values<C, D>& v, const hls::uint<4, D>& log2_width,
                             const hls::uint<4, D>& log2_height, const hls::uint<20, D>& base) {
  using namespace hls::literals;
  // u and v count texels in units of 2^-uv_frac: the texel's column and row are the 8 bits
  // above those.
  constexpr int texel = formats<C>::uv_frac;
  const auto u = hls::as_unsigned(hls::integer_bits<texel + 7, texel>(v[attr_u]));  // texel column, 8 bits
  const auto t = hls::as_unsigned(hls::integer_bits<texel + 7, texel>(v[attr_v]));  // texel row, 8 bits
  const auto u_mask = hls::wrap<hls::uint<8>>((hls::uint<9, D>(1_c) << log2_width) - 1_c);
  const auto v_mask = hls::wrap<hls::uint<8>>((hls::uint<9, D>(1_c) << log2_height) - 1_c);
  const auto column = u & u_mask;
  const auto row = t & v_mask;
  const auto index = (hls::uint<16, D>(row) << log2_width) | column;
  texel_address<C, D> a;
  a.word = hls::wrap<hls::uint<20>>(base + (index >> 2));
  a.byte = hls::bits<1, 0>(index);
  return a;
}

template <class C, class D>
hls::uint<8, D> texel_from_word(const hls::uint<32, D>& word, const hls::uint<2, D>& byte) {
  return hls::bits<7, 0>(word >> (hls::uint<5, D>(byte) << 3));
}

// The shading record: what the fill needs of a setup record.
template <class C, class D>
struct shading_record {
  std::array<plane_eq<C, D>, attributes<C>::count> planes;
  triangle_shading<C, D> shading;
  HLS_FIELDS(planes, shading)
};

template <class C, class D>
shading_record<C, D> shading_of(const triangle_record<C, D>& t) {
  shading_record<C, D> s;
  s.planes = t.planes;
  s.shading = t.shading;
  return s;
}

// The parts of the model, each written once; shade() composes them, for the hardware and
// the C-sim alike.

// Base radiance, scaled by the texel on textured triangles.
// Each part takes the schedule of its products (`mul`, the natural product unless given).
template <class C, class D, class Mul = natural_product>
counts<C, D> surface_term(const attribute_values<C, D>& v, const hls::uint<8, D>& texel, const hls::uint<1, D>& textured,
                              Mul&& mul = {}) {
  using namespace hls::literals;
  const auto base = hls::name(hls::saturate<counts<C, hls::value_domain>>(hls::floor_int(v[attr_intensity])), "base");
  const auto textured_base = hls::name(hls::wrap<counts<C, hls::value_domain>>(mul(base, texel + 1_c) >> 8), "textured_base");
  return mul.keep(hls::select(textured, textured_base, base));
}

// amplitude * max(0, 1 - |r|^2), |r|^2 with 24 fraction bits; r saturates at +-8, far
// beyond the reach of any source.
template <class C, class D, class Mul = natural_product>
counts<C, D> heat_term(const attribute_values<C, D>& v, const counts<C, D>& heat_amplitude, Mul&& mul = {}) {
  auto component = [&](int a) { return hls::name(hls::saturate<hls::sint<16>>(hls::floor_int(v[a])), attribute_name<C>(a)); };
  const auto rx = component(attr_rx), ry = component(attr_ry), rz = component(attr_rz);
  const auto rx2 = hls::name(mul(rx, rx), "rx2");
  const auto ry2 = hls::name(mul(ry, ry), "ry2");
  const auto rz2 = hls::name(mul(rz, rz), "rz2");
  const auto r2 = hls::name(mul.keep(rx2 + ry2 + rz2), "r2");
  const auto inside = hls::name(mul.keep(hls::constant<(1LL << 24)>{} - r2), "inside");  // 1 - |r|^2
  const auto falloff = hls::name(hls::saturate<hls::uint<25>>(inside), "falloff");
  return hls::wrap<counts<C, hls::value_domain>>(mul(heat_amplitude, falloff) >> 24);
}

// Depth cue: blend towards the atmosphere with transmittance min(1, tau_far + slope q).
template <class C, class D, class Mul = natural_product>
counts<C, D> depth_cue(const attribute_values<C, D>& v, const counts<C, D>& radiance,
                                      const frame_constants<C, D>& k, Mul&& mul = {}) {
  using namespace hls::literals;
  const auto q = hls::name(hls::saturate<hls::uint<24>>(hls::floor_int(v[attr_q])), "q");
  const auto tau = hls::name(hls::saturate<hls::uint<11>>(k.tau_far + (mul(k.tau_slope, q) >> 24)), "tau");
  const auto tau_clamped = hls::name(mul.keep(hls::select(tau > 1024_c, hls::uint<11>(1024), tau)), "tau_clamped");
  const auto blended = hls::name(k.atmosphere + (mul(tau_clamped, radiance - k.atmosphere) >> 10), "blended");
  return hls::saturate<hls::uint<C::count_bits>>(blended);
}

// What a caller may know of the heat term before a pixel. Hardware knows nothing ahead and
// computes it (a serial unit's schedule counts on every product); the C-sim knows that a
// triangle without a heat source (amplitude 0) has heat 0, and skips the term (and the
// stepping of its attributes).
enum class heat_term_is { computed, zero };

// One pixel of a triangle from its attribute values (and texel, when textured).
// `cut()` marks where the fill unit's shading pipeline registers (after the products);
// `mul` makes seven products and keeps five values, in the order: surface (product,
// kept), heat (three squares, |r|^2 and 1 - |r|^2 kept, a product), the radiance kept,
// depth cue (a product, the transmittance kept, a product).
template <class C, class D, class Cut, class Mul = natural_product>
counts<C, D> shade(const attribute_values<C, D>& v, const hls::uint<8, D>& texel,
                                   const hls::uint<1, D>& textured, const counts<C, D>& heat_amplitude,
                                   const frame_constants<C, D>& k, Cut&& cut, Mul&& mul = {},
                                   heat_term_is heat_known = heat_term_is::computed) {
  using namespace hls::literals;
  const auto surface = surface_term<C>(v, texel, textured, mul);
  counts<C, D> heat = 0_c;
  if (heat_known == heat_term_is::computed) heat = heat_term<C>(v, heat_amplitude, mul);
  cut();
  const auto radiance = mul.keep(hls::saturate<counts<C, hls::value_domain>>(surface + heat));
  return depth_cue<C>(v, radiance, k, mul);
}

template <class C, class D>
counts<C, D> shade(const attribute_values<C, D>& v, const hls::uint<8, D>& texel,
                                   const hls::uint<1, D>& textured, const counts<C, D>& heat_amplitude,
                                   const frame_constants<C, D>& k) {
  return shade<C>(v, texel, textured, heat_amplitude, k, [] {});
}

}  // namespace tailor::raster
