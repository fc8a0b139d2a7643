// Polygon setup, written once as a sequence of micro-steps, each with at most one multiply.
//
// setup_step(k, state, mul) performs step k; `mul(a, b)` is the only multiplication a step
// makes. The parallel setup runs every step with natural-width multipliers, its phases cut
// into pipeline stages; the serial setup runs one step a cycle through one shared
// 34x34-bit multiplier. Products are exact and every result is resized to its field, so
// both compute the same bits, and so does the untimed C-sim, which calls run_setup().
//
// Arithmetic (docs/ir-model.md): twice the area D and the three edge heights are
// normalised and inverted by Newton-Raphson (three iterations from a linear estimate, no
// divider); barycentric gradients w = (-dy2, dy1, dx2, -dx1) * 2^S / D per pixel give every
// attribute's plane; edges are walked line by line from their first line on screen.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

#include "raster/reciprocal.hpp"
#include "raster/triangle.hpp"

namespace tailor::raster {

template <class C, class D>
struct setup_state {
  using Fm = formats<C>;
  template <int W>
  using si = hls::sint<W, D>;
  template <int W>
  using ui = hls::uint<W, D>;
  static constexpr int cw = C::coord_bits;

  input_triangle<C, D> in;
  // Vertices sorted by y: top, mid, bottom.
  si<cw> tx, ty, mx, my, bx, by;
  si<cw + 1> dx1, dy1, dx2, dy2;
  std::array<si<attribute_width + 1>, attributes<C>::count> da1, da2;
  si<2 * cw + 2> p1, p2, s1, s2;
  si<Fm::line> top_line, mid_line, bot_line;
  ui<1> positive, long_is_left;
  // Reciprocals: [0] the area, [1..3] the heights of the long, upper and lower edges.
  std::array<ui<29>, 4> m;  // mantissa in [2^28, 2^29): the value is m >> z
  std::array<si<8>, 4> z;
  std::array<si<32>, 4> r;  // 1/m, 30 fraction bits
  std::array<si<32>, 4> f;  // 2 - m r
  std::array<si<Fm::weight>, 4> w;  // barycentric gradients per pixel, 24 fraction bits
  std::array<si<Fm::slope_per_subpixel>, 3> slope;  // edge x per sub-pixel of y, 16 fraction bits
  std::array<si<Fm::edge_x>, 3> edge_x;
  std::array<si<Fm::line>, 3> edge_line;
  std::array<si<Fm::products>, attributes<C>::count> gx, gy;
  std::array<si<Fm::gradient>, attributes<C>::count> dx, dy;
  std::array<si<Fm::offset>, attributes<C>::count> offset;
  HLS_FIELDS(in, tx, ty, mx, my, bx, by, dx1, dy1, dx2, dy2, da1, da2, p1, p2, s1, s2, top_line, mid_line, bot_line,
             positive, long_is_left, m, z, r, f, w, slope, edge_x, edge_line, gx, gy, dx, dy, offset)
};

// Step numbering and the phases that the parallel setup cuts into pipeline stages; the
// gradient and offset steps are as many as the configuration's attributes.
inline constexpr int setup_phase_count = 14;
template <class C>
struct setup_steps {
  static constexpr int attributes = raster::attributes<C>::count;
  static constexpr int prelude = 0;
  static constexpr int products = 1;       // 4 steps
  static constexpr int normalise = 5;
  static constexpr int estimate = 6;       // 4 steps
  static constexpr int newton = 10;        // 3 iterations x (4 + 4) steps
  static constexpr int weights = 34;       // 4 steps
  static constexpr int slopes = 38;        // 3 steps
  static constexpr int edge_starts = 41;   // 3 steps
  static constexpr int gradients = 44;     // 4 per attribute
  static constexpr int combine = gradients + 4 * attributes;
  static constexpr int offsets = combine + 1;  // 2 per attribute
  static constexpr int finish = offsets + 2 * attributes;
  static constexpr int count = finish + 1;
  // First step of each phase; a pipeline stage boundary falls before each but the first.
  static constexpr std::array<int, setup_phase_count> phase_start = {
      prelude, products, normalise, estimate, newton, newton + 4, newton + 8, newton + 12, newton + 16, newton + 20,
      weights, edge_starts, combine, finish};
};

namespace detail {

template <class T, class X>
auto fit(const X& x) {
  return hls::wrap<hls::rebind_t<T, typename X::domain>>(x);
}
template <class T, class X>
auto clamp_to(const X& x) {
  return hls::saturate<hls::rebind_t<T, typename X::domain>>(x);
}

}  // namespace detail

template <class C, class D, class Mul>
void setup_step(int k, setup_state<C, D>& s, Mul&& mul) {
  using namespace hls::literals;
  using Fm = formats<C>;
  using st = setup_state<C, D>;
  using bit = hls::uint<1, D>;
  using ss = setup_steps<C>;
  const auto& v0 = s.in.v0;
  const auto& v1 = s.in.v1;
  const auto& v2 = s.in.v2;

  if (k == ss::prelude) {
    // Sort by y (ties keep the input order), take deltas, and the lines each vertex starts.
    auto cas = [](auto& ax, auto& ay, auto& bx, auto& by, const char* what) {
      const hls::scope named{what};
      const bit swap = hls::name(by < ay, "swap");
      const auto nax = hls::select(swap, bx, ax), nay = hls::select(swap, by, ay);
      const auto nbx = hls::select(swap, ax, bx), nby = hls::select(swap, ay, by);
      ax = detail::fit<decltype(s.tx)>(nax);
      ay = detail::fit<decltype(s.tx)>(nay);
      bx = detail::fit<decltype(s.tx)>(nbx);
      by = detail::fit<decltype(s.tx)>(nby);
      hls::name(ax, "upper_x"), hls::name(ay, "upper_y"), hls::name(bx, "lower_x"), hls::name(by, "lower_y");
    };
    s.tx = v0.x, s.ty = v0.y, s.mx = v1.x, s.my = v1.y, s.bx = v2.x, s.by = v2.y;
    cas(s.tx, s.ty, s.mx, s.my, "sort_1");
    cas(s.mx, s.my, s.bx, s.by, "sort_2");
    cas(s.tx, s.ty, s.mx, s.my, "sort_3");
    s.dx1 = v1.x - v0.x;
    s.dy1 = v1.y - v0.y;
    s.dx2 = v2.x - v0.x;
    s.dy2 = v2.y - v0.y;
    for (int a = 0; a < attributes<C>::count; ++a) {
      s.da1[a] = v1.a[a] - v0.a[a];
      s.da2[a] = v2.a[a] - v0.a[a];
    }
    // Pixel centres at +1/2: the first line whose centre is at or below y.
    auto line_of = [](const auto& y) {
      return detail::fit<decltype(s.top_line)>((y + hls::constant<(1 << (Fm::S - 1)) - 1>{}) >> Fm::S);
    };
    s.top_line = line_of(s.ty);
    s.mid_line = line_of(s.my);
    s.bot_line = line_of(s.by);
    return;
  }
  if (k >= ss::products && k < ss::normalise) {
    const int i = k - ss::products;
    if (i == 0) s.p1 = detail::fit<decltype(s.p1)>(mul(s.dx1, s.dy2));
    if (i == 1) s.p2 = detail::fit<decltype(s.p2)>(mul(s.dx2, s.dy1));
    // Side of the middle vertex against the long edge.
    if (i == 2) s.s1 = detail::fit<decltype(s.s1)>(mul(detail::fit<decltype(s.dx1)>(s.mx - s.tx), detail::fit<decltype(s.dx1)>(s.by - s.ty)));
    if (i == 3) s.s2 = detail::fit<decltype(s.s2)>(mul(detail::fit<decltype(s.dx1)>(s.my - s.ty), detail::fit<decltype(s.dx1)>(s.bx - s.tx)));
    return;
  }
  if (k == ss::normalise) {
    // Twice the area, counter-clockwise on screen with y down, is -(p1 - p2).
    const auto area = s.p2 - s.p1;
    s.positive = area > 0_c;
    s.long_is_left = (s.s1 - s.s2) > 0_c;
    constexpr int area_width = 2 * st::cw + 2;
    detail::normalise29(detail::clamp_to<hls::uint<area_width>>(hls::name(area, "area")), s.m[0], s.z[0], "area");
    detail::normalise29(detail::clamp_to<hls::uint<29>>(hls::name(s.by - s.ty, "long_height")), s.m[1], s.z[1], "long_height");
    detail::normalise29(detail::clamp_to<hls::uint<29>>(hls::name(s.my - s.ty, "upper_height")), s.m[2], s.z[2], "upper_height");
    detail::normalise29(detail::clamp_to<hls::uint<29>>(hls::name(s.by - s.my, "lower_height")), s.m[3], s.z[3], "lower_height");
    return;
  }
  if (k >= ss::estimate && k < ss::newton) {
    // 1/m ~ 24/17 - 8/17 m for m in [1, 2), within 1/17.
    const int i = k - ss::estimate;
    s.r[i] = detail::reciprocal_estimate(s.m[i], mul);
    return;
  }
  if (k >= ss::newton && k < ss::weights) {
    // r <- r (2 - m r), three times.
    const int j = (k - ss::newton) % 8, i = j % 4;
    if (j < 4) {
      s.f[i] = detail::newton_factor(s.m[i], s.r[i], mul);
    } else {
      s.r[i] = detail::newton_refine(s.r[i], s.f[i], mul);
    }
    return;
  }
  if (k >= ss::weights && k < ss::slopes) {
    // w = delta * 2^S / D per pixel with 24 fraction bits = delta * r >> (34 - S - z).
    const int i = k - ss::weights;
    const auto& delta = i == 0 ? s.dy2 : i == 1 ? s.dy1 : i == 2 ? s.dx2 : s.dx1;
    const auto product = mul(delta, s.r[0]);
    const auto scaled = product >> detail::fit<hls::uint<7>>(hls::constant<Fm::recip_frac + detail::mantissa_frac - Fm::weight_frac - Fm::S>{} - s.z[0]);
    // area = -(dx1 dy2 - dx2 dy1), so the gradients are (-dy2, dy1, dx2, -dx1) / area.
    const auto signed_scaled = (i == 0 || i == 3) ? detail::fit<decltype(scaled)>(-scaled) : scaled;
    s.w[i] = detail::clamp_to<decltype(s.w[i])>(signed_scaled);
    return;
  }
  if (k >= ss::slopes && k < ss::edge_starts) {
    // Edge slope per sub-pixel of y, 16 fraction bits: dx * r >> (42 - z).
    const int e = k - ss::slopes;
    const auto dx = e == 0 ? s.bx - s.tx : e == 1 ? s.mx - s.tx : s.bx - s.mx;
    const auto product = mul(detail::fit<decltype(s.dx1)>(dx), s.r[e + 1]);
    s.slope[e] = detail::clamp_to<decltype(s.slope[e])>(product >> detail::fit<hls::uint<7>>(hls::constant<Fm::recip_frac + detail::mantissa_frac - Fm::edge_frac>{} - s.z[e + 1]));
    return;
  }
  if (k >= ss::edge_starts && k < ss::gradients) {
    // x at the centre of the edge's first line on screen: x_from + slope (y_centre - y_from).
    const int e = k - ss::edge_starts;
    const auto& from_x = e == 2 ? s.mx : s.tx;
    const auto& from_y = e == 2 ? s.my : s.ty;
    const auto& first = e == 2 ? s.mid_line : s.top_line;
    const auto line = hls::select(first < 0_c, 0_c, first);
    const auto centre = (hls::widen<Fm::coord + 1>(line) << Fm::S) + hls::constant<(1 << (Fm::S - 1))>{};
    const auto product = mul(s.slope[e], detail::fit<decltype(s.dx1)>(centre - from_y));
    s.edge_line[e] = detail::fit<decltype(s.edge_line[e])>(line);
    s.edge_x[e] = detail::fit<decltype(s.edge_x[e])>((hls::widen<Fm::edge_x>(from_x) << Fm::edge_frac) + product);
    return;
  }
  if (k >= ss::gradients && k < ss::combine) {
    const int a = (k - ss::gradients) / 4, j = (k - ss::gradients) % 4;
    if (j == 0) s.gx[a] = detail::fit<decltype(s.gx[a])>(mul(s.da1[a], s.w[0]));
    if (j == 1) s.gx[a] = detail::fit<decltype(s.gx[a])>(s.gx[a] + mul(s.da2[a], s.w[1]));
    if (j == 2) s.gy[a] = detail::fit<decltype(s.gy[a])>(mul(s.da1[a], s.w[2]));
    if (j == 3) s.gy[a] = detail::fit<decltype(s.gy[a])>(s.gy[a] + mul(s.da2[a], s.w[3]));
    return;
  }
  if (k == ss::combine) {
    // Each attribute's gradients carry its group's fraction bits (the planes' F at most):
    // the bits below are zero, so a group interpolates no finer than it asked.
    auto combine = [&]<int A>() {
      constexpr int coarse = Fm::F - attributes<C>::fraction_bits(A);
      auto gradient = [&](const auto& g) {
        if constexpr (coarse == 0) {
          return detail::clamp_to<hls::sint<Fm::gradient>>(g >> (Fm::weight_frac - Fm::F));
        } else {
          const auto rounded = detail::clamp_to<hls::sint<Fm::gradient - coarse>>(g >> (Fm::weight_frac - Fm::F + coarse));
          return detail::fit<hls::sint<Fm::gradient>>(hls::widen<Fm::gradient>(rounded) << coarse);
        }
      };
      s.dx[A] = gradient(s.gx[A]);
      s.dy[A] = gradient(s.gy[A]);
    };
    [&]<std::size_t... A>(std::index_sequence<A...>) {
      (combine.template operator()<static_cast<int>(A)>(), ...);
    }(std::make_index_sequence<attributes<C>::count>{});
    return;
  }
  if (k >= ss::offsets && k < ss::finish) {
    // a(0, 0) = a0 + (dx (8 - x0) + dy (8 - y0)) / 16: the two products.
    const int a = (k - ss::offsets) / 2, j = (k - ss::offsets) % 2;
    const auto centre = hls::constant<(1 << (Fm::S - 1))>{};
    if (j == 0) s.offset[a] = detail::fit<decltype(s.offset[a])>(mul(s.dx[a], detail::fit<decltype(s.dx1)>(centre - v0.x)));
    if (j == 1) s.offset[a] = detail::fit<decltype(s.offset[a])>(s.offset[a] + mul(s.dy[a], detail::fit<decltype(s.dx1)>(centre - v0.y)));
    return;
  }
  (void)sizeof(st);
}

// The record, from a state on which every step has run.
template <class C, class D>
triangle_record<C, D> setup_result(const setup_state<C, D>& s) {
  using namespace hls::literals;
  using Fm = formats<C>;
  triangle_record<C, D> t;
  const auto first = hls::select(s.top_line < 0_c, 0_c, s.top_line);
  const auto end = hls::select(s.bot_line > hls::constant<C::height>{}, hls::sint<Fm::line, D>(hls::constant<C::height>{}), s.bot_line);
  t.first_line = detail::fit<decltype(t.first_line)>(first);
  t.end_line = detail::fit<decltype(t.end_line)>(end);
  t.mid_line = detail::fit<decltype(t.mid_line)>(s.mid_line);
  t.valid = s.positive & (first < end);
  t.long_is_left = s.long_is_left;
  auto walk = [&](int e) {
    edge_walk<C, D> w;
    w.x = hls::from_raw<edge_position<C>>(s.edge_x[e]);
    w.step = hls::from_raw<edge_step<C>>(hls::widen<Fm::slope>(s.slope[e]) << Fm::S);  // per sub-pixel to per line
    return w;
  };
  t.long_edge = walk(0);
  t.upper_edge = walk(1);
  t.lower_edge = walk(2);
  for (int a = 0; a < attributes<C>::count; ++a) {
    // The steps' raw integers hold F fraction bits here (the offsets F + S): the record's
    // planes say so in their type.
    t.planes[a].a = hls::from_raw<attribute_value<C>>((hls::widen<Fm::plane>(s.in.v0.a[a]) << Fm::F) + (s.offset[a] >> Fm::S));
    t.planes[a].dx = hls::from_raw<attribute_gradient<C>>(s.dx[a]);
    t.planes[a].dy = hls::from_raw<attribute_gradient<C>>(s.dy[a]);
  }
  t.shading = s.in.shading;
  return t;
}

// The whole setup as one function: all steps in order with natural-width multipliers.
// `cut(phase)` runs before each phase after the first (a pipeline stage in the parallel unit).
template <class C, class D, class Cut>
triangle_record<C, D> run_setup(const input_triangle<C, D>& in, Cut&& cut) {
  setup_state<C, D> s;
  s.in = in;
  auto natural = [](const auto& a, const auto& b) { return a * b; };
  std::size_t phase = 0;
  for (int k = 0; k < setup_steps<C>::count; ++k) {
    if (phase + 1 < setup_steps<C>::phase_start.size() && k == setup_steps<C>::phase_start[phase + 1]) {
      ++phase;
      hls::name_fields(s);  // what crosses the stage boundary reads by its field's name
      cut(static_cast<int>(phase));
    }
    setup_step<C>(k, s, natural);
  }
  return setup_result(s);
}

template <class C, class D>
triangle_record<C, D> run_setup(const input_triangle<C, D>& in) {
  return run_setup<C>(in, [](int) {});
}

namespace detail {
[[noreturn, gnu::cold, gnu::noinline]] inline void setup_while_tracing() {
  throw std::logic_error("setup_in_order: the untimed C-sim runs outside tracing (a builder is active)");
}
template <class C, std::size_t... K>
void setup_steps_in_order(setup_state<C, hls::value_domain>& s, std::index_sequence<K...>) {
  auto natural = [](const auto& a, const auto& b) { return a * b; };
  (setup_step<C>(static_cast<int>(K), s, natural), ...);
}
}  // namespace detail

// run_setup() as the untimed C-sims need it: setup_step() for every step in order, then
// setup_result(), as run_setup() does (its stage cuts and field names are no-ops in the value
// domain), but with each step's number a constant, so that the compiler keeps only that step's
// arithmetic; out of line with every callee inlined (gnu::flatten), so that it folds the
// datapath functions' constant arguments. The same record, bit for bit (ColourCsim.SetupIsRunSetup,
// and the infrared frames' hashes). Once it has checked that no builder is active, the
// compiler knows it, and every hls::scope in the inlined steps (a test of the builder) folds.
template <class C>
[[gnu::flatten, gnu::noinline]] triangle_record<C, hls::value_domain> setup_in_order(const input_triangle<C, hls::value_domain>& t) {
  if (hls::net::builder::active() != nullptr) [[unlikely]] detail::setup_while_tracing();
  setup_state<C, hls::value_domain> s;
  s.in = t;
  detail::setup_steps_in_order<C>(s, std::make_index_sequence<setup_steps<C>::count>{});
  return setup_result(s);
}

}  // namespace tailor::raster
