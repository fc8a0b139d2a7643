// Bit-level operations of both domains: slices, concatenation, reductions, reinterpretation.
//
// Free functions mirror the members (x.bits<Hi, Lo>()) so that generic code does not need
// `x.template bits<Hi, Lo>()`.
#pragma once

#include "hls/operators.hpp"

namespace hls {

template <int Hi, int Lo, int W, bool S, class D>
constexpr auto bits(const int_t<W, S, D>& x) {
  return x.template bits<Hi, Lo>();
}

template <int I, int W, bool S, class D>
constexpr auto bit(const int_t<W, S, D>& x) {
  return x.template bit<I>();
}

// x in W bits, same signedness and domain (a widening, so nothing is lost).
template <int W, int W0, bool S, class D>
constexpr int_t<W, S, D> widen(const int_t<W0, S, D>& x) {
  static_assert(W >= W0, "hls::widen: the target is narrower; use hls::wrap or hls::saturate");
  return x;
}

// The same bits read as signed, or as unsigned (no change in hardware).
template <int W, bool S, class D>
constexpr int_t<W, true, D> as_signed(const int_t<W, S, D>& x) {
  if constexpr (std::is_same_v<D, value_domain>) {
    return int_t<W, true, D>::from_bits(x.to_bits());
  } else {
    return int_t<W, true, D>::from_node(net::builder::current().resize(x.node(), W, true));
  }
}
template <int W, bool S, class D>
constexpr int_t<W, false, D> as_unsigned(const int_t<W, S, D>& x) {
  if constexpr (std::is_same_v<D, value_domain>) {
    return int_t<W, false, D>::from_bits(x.to_bits());
  } else {
    return int_t<W, false, D>::from_node(net::builder::current().resize(x.node(), W, false));
  }
}

namespace detail {
template <class... Ts>
inline constexpr int total_width = (Ts::width + ...);

template <class... Ds>
using domain_of_all = std::conditional_t<(std::is_same_v<Ds, traced_domain> || ...), traced_domain, value_domain>;
}  // namespace detail

// Concatenation, first argument most significant; the result is unsigned.
template <int... Ws, bool... Ss, class... Ds>
constexpr auto cat(const int_t<Ws, Ss, Ds>&... parts) {
  constexpr int W = (Ws + ...);
  detail::check_result_width<W>();
  using D = detail::domain_of_all<Ds...>;
  if constexpr (std::is_same_v<D, value_domain> && W <= 64) {
    // One native word: each part's bits are below 2^Ws, so the result is canonical as it is.
    std::uint64_t r = 0;
    ((r = (Ws >= 64 ? 0 : r << (Ws % 64)) | static_cast<std::uint64_t>(parts.to_bits())), ...);
    return int_t<W, false, value_domain>::from_raw(r);
  } else if constexpr (std::is_same_v<D, value_domain>) {
    u128 r = 0;
    ((r = (Ws >= 128 ? 0 : r << Ws) | parts.to_bits()), ...);
    return int_t<W, false, value_domain>::from_bits(r);
  } else {
    return int_t<W, false, traced_domain>::from_node(
        net::builder::current().make(net::op::concat, W, false, {detail::node_of(parts)...}));
  }
}

namespace detail {
template <net::op Kind, int W, bool S, class D>
constexpr int_t<1, false, D> reduce(const int_t<W, S, D>& x) {
  if constexpr (std::is_same_v<D, value_domain>) {
    const u128 v = x.to_bits();
    bool r = false;
    if constexpr (Kind == net::op::reduce_and) r = v == max_value<W, false>();
    if constexpr (Kind == net::op::reduce_or) r = v != 0;
    if constexpr (Kind == net::op::reduce_xor) {
      r = (__builtin_popcountll(static_cast<std::uint64_t>(v)) + __builtin_popcountll(static_cast<std::uint64_t>(v >> 64))) & 1;
    }
    return int_t<1, false, D>::from_raw(r ? 1 : 0);
  } else {
    return int_t<1, false, D>::from_node(net::builder::current().make(Kind, 1, false, {x.node()}));
  }
}
}  // namespace detail

template <int W, bool S, class D>
constexpr int_t<1, false, D> and_reduce(const int_t<W, S, D>& x) {
  return detail::reduce<net::op::reduce_and>(x);
}
template <int W, bool S, class D>
constexpr int_t<1, false, D> or_reduce(const int_t<W, S, D>& x) {
  return detail::reduce<net::op::reduce_or>(x);
}
template <int W, bool S, class D>
constexpr int_t<1, false, D> xor_reduce(const int_t<W, S, D>& x) {
  return detail::reduce<net::op::reduce_xor>(x);
}

// Bit `index` of x, where index is a run-time value (a multiplexer).
template <int W, bool S, class D1, int WI, class D2>
constexpr auto bit_at(const int_t<W, S, D1>& x, const int_t<WI, false, D2>& index) {
  return bits<0, 0>(as_unsigned(x) >> index);
}

}  // namespace hls
