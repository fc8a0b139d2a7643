// Spans: a triangle's pixels on one line, its depth on that line, and the walk that makes
// them line by line from a setup record.
#pragma once

#include "raster/triangle.hpp"

namespace tailor::raster {

template <class C, class D>
using pixel_x = hls::uint<C::x_bits, D>;
template <class C, class D>
using line_y = hls::uint<C::y_bits, D>;
// A group of C::lanes pixels on a line (the fill's unit of work).
template <class C, class D>
using group_index = hls::uint<C::group_bits, D>;
template <class C, class D>
using triangle_id = hls::uint<C::triangle_bits, D>;

// q(x) = c + m x along one line (F fraction bits below q's unit): depth for visibility.
template <class C, class D>
struct depth_line {
  attribute_value<C, D> c;
  attribute_gradient<C, D> m;
  HLS_FIELDS(c, m)
};

template <class C, class D>
struct span {
  line_y<C, D> y;
  pixel_x<C, D> x0, x1;  // inclusive
  triangle_id<C, D> tri;
  depth_line<C, D> depth;
  HLS_FIELDS(y, x0, x1, tri, depth)
};

template <class C, class D>
struct span_extent {
  hls::uint<1, D> nonempty;
  pixel_x<C, D> x0, x1;
  HLS_FIELDS(nonempty, x0, x1)
};

// Pixels whose centres lie in [left, right) on a line, clipped to the screen; a centre is at
// x + 1/2. The rounding works on the edges' raw integers (S + 16 fraction bits).
template <class C, class D>
span_extent<C, D> extent(const edge_position<C, D>& left, const edge_position<C, D>& right) {
  using namespace hls::literals;
  constexpr int shift = edge_position<C, D>::frac_bits;
  constexpr long long half = 1LL << (shift - 1), below_one = (1LL << shift) - 1;
  auto ceil_centre = [&](const auto& e) { return (hls::raw(e) - hls::constant<half>{} + hls::constant<below_one>{}) >> shift; };
  const auto first = ceil_centre(left);
  const auto last = ceil_centre(right) - 1_c;
  const auto hi = hls::constant<C::width - 1>{};
  span_extent<C, D> s;
  s.nonempty = (first <= last) & (first <= hi) & (last >= 0_c);
  s.x0 = hls::wrap<pixel_x<C, hls::value_domain>>(hls::select(first < 0_c, 0_c, hls::select(first > hi, hi, first)));
  s.x1 = hls::wrap<pixel_x<C, hls::value_domain>>(hls::select(last < 0_c, 0_c, hls::select(last > hi, hi, last)));
  return s;
}

// Where the walk of one triangle stands: the line, both edges' x, and its depth line.
template <class C, class D>
struct walk_state {
  hls::sint<formats<C>::record_line, D> y;
  edge_position<C, D> long_x, short_x;
  hls::uint<1, D> on_lower;
  attribute_value<C, D> c;
  HLS_FIELDS(y, long_x, short_x, on_lower, c)
};

// The walk at the triangle's first line on screen; the depth line needs one multiply.
template <class C, class D, class Mul>
walk_state<C, D> walk_start(const triangle_record<C, D>& t, Mul&& mul) {
  using namespace hls::literals;
  walk_state<C, D> w;
  w.y = t.first_line;
  w.long_x = t.long_edge.x;
  w.on_lower = t.mid_line <= t.first_line;
  w.short_x = hls::select(w.on_lower, t.lower_edge.x, t.upper_edge.x);
  w.c = hls::wrap<attribute_value<C>>(t.planes[attr_q].a + mul(t.planes[attr_q].dy, t.first_line));
  return w;
}

// The span of the current line (if any pixel), for triangle `id`.
template <class C, class D>
span<C, D> walk_span(const triangle_record<C, D>& t, const walk_state<C, D>& w, const triangle_id<C, D>& id,
                     hls::uint<1, D>& nonempty) {
  const auto left = hls::select(t.long_is_left, w.long_x, w.short_x);
  const auto right = hls::select(t.long_is_left, w.short_x, w.long_x);
  const auto e = extent<C>(hls::wrap<edge_position<C>>(left), hls::wrap<edge_position<C>>(right));
  span<C, D> s;
  s.y = hls::wrap<line_y<C, hls::value_domain>>(w.y);
  s.x0 = e.x0;
  s.x1 = e.x1;
  s.tri = id;
  s.depth.c = w.c;
  s.depth.m = t.planes[attr_q].dx;
  nonempty = e.nonempty;
  return s;
}

// The walk one line down: both edges step, the short side changes edge at the middle line.
template <class C, class D>
walk_state<C, D> walk_next(const triangle_record<C, D>& t, const walk_state<C, D>& w) {
  using namespace hls::literals;
  using Fm = formats<C>;
  walk_state<C, D> n;
  n.y = hls::wrap<hls::sint<Fm::record_line>>(w.y + 1_c);
  n.long_x = hls::wrap<edge_position<C>>(w.long_x + t.long_edge.step);
  const auto upper_next = hls::wrap<edge_position<C>>(w.short_x + t.upper_edge.step);
  const auto lower_next = hls::wrap<edge_position<C>>(w.short_x + t.lower_edge.step);
  const hls::uint<1, D> switching = (!w.on_lower) & (n.y == t.mid_line);
  n.on_lower = w.on_lower | switching;
  n.short_x = hls::select(switching, t.lower_edge.x, hls::select(w.on_lower, lower_next, upper_next));
  n.c = hls::wrap<attribute_value<C>>(w.c + t.planes[attr_q].dy);
  return n;
}

template <class C, class D>
hls::uint<1, D> walk_done(const triangle_record<C, D>& t, const walk_state<C, D>& w) {
  return w.y >= t.end_line;
}

}  // namespace tailor::raster
