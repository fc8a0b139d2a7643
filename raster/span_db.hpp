// The span database of a line: visible spans sorted by x, covering the whole line, each
// with the depth line of its triangle. A new span is clipped against the spans in front of
// it and splits the ones it hides, also where the two cross in depth.
//
// A line starts as one background span (q = 0: infinitely far), so clearing costs one
// entry per line and every pixel is filled exactly once. Where two spans are equally
// deep, the one already in the database stays in front.
#pragma once

#include <array>

#include "raster/spans.hpp"

namespace tailor::raster {

template <class C, class D>
struct db_entry {
  pixel_x<C, D> x0, x1;
  triangle_id<C, D> tri;
  depth_line<C, D> depth;
  HLS_FIELDS(x0, x1, tri, depth)
};

template <class C>
constexpr long long background_id = (1LL << C::triangle_bits) - 1;

template <class C, class D>
db_entry<C, D> background_entry() {
  db_entry<C, D> e;
  e.x0 = hls::uint<C::x_bits>(0);
  e.x1 = hls::uint<C::x_bits>(C::width - 1);
  e.tri = hls::uint<C::triangle_bits>(background_id<C>);
  return e;  // depth 0: behind everything
}

template <class C, class D>
db_entry<C, D> entry_of(const span<C, D>& s) {
  db_entry<C, D> e;
  e.x0 = s.x0;
  e.x1 = s.x1;
  e.tri = s.tri;
  e.depth = s.depth;
  return e;
}

// Up to four pieces that replace one entry E when span N is inserted, in x order: E's part
// left of N, the overlap split where the depths cross, E's part right of N.
template <class C, class D>
struct resolution {
  std::array<db_entry<C, D>, 4> piece;
  std::array<hls::uint<1, D>, 4> used;
  HLS_FIELDS(piece, used)
};

namespace detail {

// floor(num / den) saturated to `Q` bits (den > 0): the restoring recurrence, unrolled.
template <int Q, int NW, int DW, class D>
hls::uint<Q, D> divide_saturating(const hls::uint<NW, D>& num, const hls::uint<DW, D>& den) {
  using namespace hls::literals;
  auto rem = hls::uint<NW, D>(num);
  hls::uint<Q, D> q;
  const auto saturated = num >= hls::cat(den, hls::uint<Q>(0));
  for (int i = Q - 1; i >= 0; --i) {
    const auto shifted = hls::uint<DW + Q, D>(den) << i;
    const auto fits = rem >= shifted;
    rem = hls::wrap<hls::uint<NW>>(hls::select(fits, rem - shifted, rem));
    q = hls::wrap<hls::uint<Q>>(hls::cat(hls::bits<(Q > 1 ? Q - 2 : 0), 0>(q), fits));
    if constexpr (Q == 1) q = hls::wrap<hls::uint<Q>>(fits);
  }
  return hls::select(saturated, hls::uint<Q, D>::max(), q);
}

}  // namespace detail

// q_N(x) - q_E(x) at a pixel: positive where N is nearer.
template <class C, class D>
auto depth_difference(const depth_line<C, D>& n, const depth_line<C, D>& e, const pixel_x<C, D>& x) {
  return (n.c - e.c) + (n.m - e.m) * x;
}

template <class C, class D>
resolution<C, D> resolve(const db_entry<C, D>& e, const db_entry<C, D>& n) {
  using namespace hls::literals;
  resolution<C, D> r;
  const hls::uint<1, D> overlaps = (e.x0 <= n.x1) & (e.x1 >= n.x0);
  const auto s = hls::select(e.x0 > n.x0, e.x0, n.x0);
  const auto t = hls::select(e.x1 < n.x1, e.x1, n.x1);
  // Depths and slopes as raw integers of their one format: whose sign tells the winner, and
  // whose ratio is a count of pixels.
  const auto ds = hls::raw(depth_difference<C>(n.depth, e.depth, s));
  const auto dt = hls::raw(depth_difference<C>(n.depth, e.depth, t));
  const hls::uint<1, D> front_s = ds > 0_c, front_t = dt > 0_c;
  // Where the depths cross: k pixels from s keep s's winner; k = floor(num / |slope|) + 1.
  const auto slope = hls::raw(n.depth.m - e.depth.m);
  const auto magnitude = hls::select(slope < 0_c, -slope, slope);
  const auto numerator = hls::select(front_s, ds - 1_c, -ds);
  const auto quotient = detail::divide_saturating<C::x_bits + 1>(
      hls::saturate<hls::uint<formats<C>::plane + 2>>(numerator), hls::saturate<hls::uint<formats<C>::gradient + 1>>(magnitude));
  const auto width_minus_one = t - s;
  const auto k = hls::select(quotient >= width_minus_one, width_minus_one, quotient) + 1_c;
  const auto split = hls::wrap<pixel_x<C, hls::value_domain>>(s + k);  // first pixel of the second part
  const hls::uint<1, D> crossing = front_s != front_t;

  auto part = [](const db_entry<C, D>& from, const auto& x0, const auto& x1) {
    db_entry<C, D> p = from;
    p.x0 = hls::wrap<pixel_x<C, hls::value_domain>>(x0);
    p.x1 = hls::wrap<pixel_x<C, hls::value_domain>>(x1);
    return p;
  };
  const auto winner_s = [&] {
    db_entry<C, D> w = e;
    hls::when(front_s, [&] { w = n; });
    return w;
  }();
  const auto winner_t = [&] {
    db_entry<C, D> w = e;
    hls::when(front_t, [&] { w = n; });
    return w;
  }();
  r.piece[0] = part(e, e.x0, s - 1_c);
  r.used[0] = overlaps & (e.x0 < s);
  r.piece[1] = part(winner_s, s, hls::select(crossing, split - 1_c, t));
  r.used[1] = overlaps;
  r.piece[2] = part(winner_t, split, t);
  r.used[2] = overlaps & crossing;
  r.piece[3] = part(e, t + 1_c, e.x1);
  r.used[3] = overlaps & (e.x1 > t);
  // Without an overlap, E stays as it is.
  hls::when(!overlaps, [&] {
    r.piece[0] = e;
    r.used[0] = 1_c;
  });
  return r;
}

// Whether `next` continues `last` (same triangle, adjacent): then they merge into one entry.
template <class C, class D>
hls::uint<1, D> continues(const db_entry<C, D>& last, const db_entry<C, D>& next) {
  using namespace hls::literals;
  return (last.tri == next.tri) & ((last.x1 + 1_c) == next.x0);
}

// The untimed insertion, for the C-sim: the same resolve() and merge rule the insertion
// units use. Returns false (database unchanged) when the result needs more than
// C::db_entries entries: the documented overflow policy drops the new span.
template <class C>
struct line_db {
  std::array<db_entry<C, hls::value_domain>, C::db_entries> entry;
  int count = 0;
  int peak = 0;
  void clear() {
    entry[0] = background_entry<C, hls::value_domain>();
    count = 1;
  }
  bool insert(const db_entry<C, hls::value_domain>& n) {
    // Entries are sorted, adjacent and cover the line: only the run that overlaps the new
    // span changes (resolve() leaves any other entry as it is), so resolve just that run.
    const auto nx0 = n.x0.to_uint64(), nx1 = n.x1.to_uint64();
    int first = 0;
    while (first < count && entry[static_cast<std::size_t>(first)].x1.to_uint64() < nx0) ++first;
    int last = first;
    while (last + 1 < count && entry[static_cast<std::size_t>(last + 1)].x0.to_uint64() <= nx1) ++last;
    // The new entries from the one before the run to the end, merged as the insertion
    // units merge: an entry that continues the previous one extends it.
    const int from = first > 0 ? first - 1 : 0;
    auto& out = scratch_;  // kept between calls: not cleared, every slot used is written first
    int size = 0;
    auto append = [&](const db_entry<C, hls::value_domain>& e) {
      if (size > 0 && static_cast<bool>(continues<C>(out[static_cast<std::size_t>(size - 1)], e))) {
        out[static_cast<std::size_t>(size - 1)].x1 = e.x1;
      } else {
        out[static_cast<std::size_t>(size++)] = e;
      }
    };
    for (int i = from; i < first; ++i) append(entry[static_cast<std::size_t>(i)]);
    for (int i = first; i <= last; ++i) {
      const auto r = resolve<C>(entry[static_cast<std::size_t>(i)], n);
      for (int p = 0; p < 4; ++p) {
        if (static_cast<bool>(r.used[p])) append(r.piece[p]);
      }
    }
    for (int i = last + 1; i < count; ++i) append(entry[static_cast<std::size_t>(i)]);
    const int total = from + size;
    if (total > C::db_entries) return false;
    for (int i = 0; i < size; ++i) entry[static_cast<std::size_t>(from + i)] = out[static_cast<std::size_t>(i)];
    count = total;
    peak = std::max(peak, count);
    return true;
  }

 private:
  std::array<db_entry<C, hls::value_domain>, 5 * C::db_entries> scratch_;
};

}  // namespace tailor::raster
