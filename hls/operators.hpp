// Arithmetic, bitwise, shift and comparison operators of hls integers, in both domains.
//
// Result types follow ac_int (see width_rules.hpp). A value-domain operand meeting a
// traced one becomes a constant node; a hls::constant<V> takes the domain of the other side.
#pragma once

#include <algorithm>
#include <stdexcept>

#include "hls/traced_int.hpp"
#include "hls/value_int.hpp"

namespace hls {

namespace detail {

template <class D1, class D2>
using common_domain =
    std::conditional_t<std::is_same_v<D1, traced_domain> || std::is_same_v<D2, traced_domain>, traced_domain,
                       value_domain>;

template <class D1, class D2>
inline constexpr bool both_value = std::is_same_v<D1, value_domain> && std::is_same_v<D2, value_domain>;

// The node of an operand in the traced domain (a value becomes a constant).
template <int W, bool S, class D>
std::uint32_t node_of(const int_t<W, S, D>& x) {
  if constexpr (std::is_same_v<D, traced_domain>) {
    return x.node();
  } else {
    return net::builder::current().constant(W, S, x.to_bits());
  }
}

// Operand resized to (W, S), as the netlist invariant asks of arithmetic operands.
template <int W, bool S, int W1, bool S1, class D1>
std::uint32_t operand(const int_t<W1, S1, D1>& x) {
  return net::builder::current().resize(node_of(x), W, S);
}

template <int W, bool S, int W1, bool S1, class D1, int W2, bool S2, class D2>
int_t<W, S, traced_domain> traced_binary(net::op kind, const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  return int_t<W, S, traced_domain>::from_node(
      net::builder::current().make(kind, W, S, {operand<W, S>(a), operand<W, S>(b)}));
}

template <int W>
constexpr void check_result_width() {
  static_assert(W <= max_width, "hls: the result of this operator would be wider than 128 bits");
}

}  // namespace detail

// A constant operand takes the domain of the other side.
#define HLS_CONSTANT_OPERANDS(OP)                                                        \
  template <int W, bool S, class D, long long V>                                         \
  constexpr auto operator OP(const int_t<W, S, D>& a, constant<V> c) {                   \
    return a OP typename constant<V>::template as<D>(c);                                 \
  }                                                                                      \
  template <int W, bool S, class D, long long V>                                         \
  constexpr auto operator OP(constant<V> c, const int_t<W, S, D>& b) {                   \
    return typename constant<V>::template as<D>(c) OP b;                                 \
  }

template <int W1, bool S1, class D1, int W2, bool S2, class D2>
constexpr auto operator+(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  constexpr int W = rules::plus_width(W1, S1, W2, S2);
  constexpr bool S = rules::plus_signed(S1, S2);
  detail::check_result_width<W>();
  if constexpr (detail::both_value<D1, D2>) {
    using R = int_t<W, S, value_domain>;
    using St = typename R::storage;
    return R::from_raw(static_cast<St>(static_cast<St>(a.raw()) + static_cast<St>(b.raw())));
  } else {
    return detail::traced_binary<W, S>(net::op::add, a, b);
  }
}
HLS_CONSTANT_OPERANDS(+)

template <int W1, bool S1, class D1, int W2, bool S2, class D2>
constexpr auto operator-(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  constexpr int W = rules::minus_width(W1, S1, W2, S2);
  constexpr bool S = rules::minus_signed(S1, S2);
  detail::check_result_width<W>();
  if constexpr (detail::both_value<D1, D2>) {
    using R = int_t<W, S, value_domain>;
    using St = typename R::storage;
    return R::from_raw(static_cast<St>(static_cast<St>(a.raw()) - static_cast<St>(b.raw())));
  } else {
    return detail::traced_binary<W, S>(net::op::sub, a, b);
  }
}
HLS_CONSTANT_OPERANDS(-)

template <int W1, bool S1, class D1, int W2, bool S2, class D2>
constexpr auto operator*(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  constexpr int W = rules::mult_width(W1, S1, W2, S2);
  constexpr bool S = rules::mult_signed(S1, S2);
  detail::check_result_width<W>();
  if constexpr (detail::both_value<D1, D2>) {
    using R = int_t<W, S, value_domain>;
    using St = typename R::storage;
    return R::from_raw(static_cast<St>(static_cast<St>(a.raw()) * static_cast<St>(b.raw())));
  } else {
    return detail::traced_binary<W, S>(net::op::mul, a, b);
  }
}
HLS_CONSTANT_OPERANDS(*)

#define HLS_BITWISE_OPERATOR(OP, KIND)                                                          \
  template <int W1, bool S1, class D1, int W2, bool S2, class D2>                               \
  constexpr auto operator OP(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {          \
    constexpr int W = rules::logic_width(W1, S1, W2, S2);                                       \
    constexpr bool S = rules::logic_signed(S1, S2);                                             \
    detail::check_result_width<W>();                                                            \
    if constexpr (detail::both_value<D1, D2>) {                                                 \
      using R = int_t<W, S, value_domain>;                                                      \
      using St = typename R::storage;                                                           \
      return R::from_raw(static_cast<St>(static_cast<St>(a.raw()) OP static_cast<St>(b.raw()))); \
    } else {                                                                                    \
      return detail::traced_binary<W, S>(net::op::KIND, a, b);                                  \
    }                                                                                           \
  }                                                                                             \
  HLS_CONSTANT_OPERANDS(OP)

HLS_BITWISE_OPERATOR(&, bit_and)
HLS_BITWISE_OPERATOR(|, bit_or)
HLS_BITWISE_OPERATOR(^, bit_xor)
#undef HLS_BITWISE_OPERATOR

template <int W, bool S, class D>
constexpr auto operator-(const int_t<W, S, D>& a) {
  constexpr int RW = rules::neg_width(W);
  detail::check_result_width<RW>();
  if constexpr (std::is_same_v<D, value_domain>) {
    using R = int_t<RW, true, value_domain>;
    using St = typename R::storage;
    return R::from_raw(static_cast<St>(-static_cast<St>(a.raw())));
  } else {
    return int_t<RW, true, traced_domain>::from_node(
        net::builder::current().make(net::op::neg, RW, true, {detail::operand<RW, true>(a)}));
  }
}

template <int W, bool S, class D>
constexpr int_t<W, S, D> operator+(const int_t<W, S, D>& a) {
  return a;
}

// Bitwise complement keeps width and signedness (ac_int widens it; hardware does not).
template <int W, bool S, class D>
constexpr int_t<W, S, D> operator~(const int_t<W, S, D>& a) {
  if constexpr (std::is_same_v<D, value_domain>) {
    return int_t<W, S, value_domain>::from_raw(detail::canonical<W, S>(~a.raw()));
  } else {
    return int_t<W, S, traced_domain>::from_node(net::builder::current().make(net::op::bit_not, W, S, {a.node()}));
  }
}

// Logical operators on single bits (both sides evaluated: they are wires).
template <class D1, class D2>
constexpr auto operator&&(const int_t<1, false, D1>& a, const int_t<1, false, D2>& b) {
  return a & b;
}
template <class D1, class D2>
constexpr auto operator||(const int_t<1, false, D1>& a, const int_t<1, false, D2>& b) {
  return a | b;
}
template <class D>
constexpr int_t<1, false, D> operator!(const int_t<1, false, D>& a) {
  return ~a;
}

// ---- shifts: the result keeps the width of the shifted operand ----

namespace detail {

template <int W, bool S>
constexpr int_t<W, S, value_domain> value_shl(const int_t<W, S, value_domain>& x, std::uint64_t n) {
  using St = typename int_t<W, S, value_domain>::storage;
  using U = typename unsigned_of<St>::type;
  if (n >= static_cast<std::uint64_t>(W)) return {};
  return int_t<W, S, value_domain>::from_raw(canonical<W, S>(static_cast<U>(static_cast<U>(x.raw()) << n)));
}

template <int W, bool S>
constexpr int_t<W, S, value_domain> value_shr(const int_t<W, S, value_domain>& x, std::uint64_t n) {
  if constexpr (S) {
    const std::uint64_t by = std::min<std::uint64_t>(n, W - 1);
    return int_t<W, S, value_domain>::from_raw(x.raw() >> by);
  } else {
    if (n >= static_cast<std::uint64_t>(W)) return {};
    return int_t<W, S, value_domain>::from_raw(x.raw() >> n);
  }
}

template <std::integral T>
constexpr std::uint64_t shift_amount(T n) {
  if constexpr (std::is_signed_v<T>) {
    if (n < 0) throw std::out_of_range("hls: negative shift amount");
  }
  return static_cast<std::uint64_t>(n);
}

}  // namespace detail

template <int W, bool S, class D, std::integral T>
constexpr int_t<W, S, D> operator<<(const int_t<W, S, D>& x, T n) {
  const std::uint64_t by = detail::shift_amount(n);
  if constexpr (std::is_same_v<D, value_domain>) {
    return detail::value_shl(x, by);
  } else {
    const int amount = static_cast<int>(std::min<std::uint64_t>(by, W));
    return int_t<W, S, D>::from_node(net::builder::current().make(net::op::shl, W, S, {x.node()}, amount));
  }
}

template <int W, bool S, class D, std::integral T>
constexpr int_t<W, S, D> operator>>(const int_t<W, S, D>& x, T n) {
  const std::uint64_t by = detail::shift_amount(n);
  if constexpr (std::is_same_v<D, value_domain>) {
    return detail::value_shr(x, by);
  } else {
    const int amount = static_cast<int>(std::min<std::uint64_t>(by, W));
    return int_t<W, S, D>::from_node(net::builder::current().make(net::op::shr, W, S, {x.node()}, amount));
  }
}

template <int W, bool S, class D, long long V>
constexpr int_t<W, S, D> operator<<(const int_t<W, S, D>& x, constant<V>) {
  static_assert(V >= 0, "hls: negative shift amount");
  return x << V;
}
template <int W, bool S, class D, long long V>
constexpr int_t<W, S, D> operator>>(const int_t<W, S, D>& x, constant<V>) {
  static_assert(V >= 0, "hls: negative shift amount");
  return x >> V;
}

// Shift by a run-time amount (a barrel shifter in hardware).
template <int W, bool S, class D1, int WN, class D2>
constexpr auto operator<<(const int_t<W, S, D1>& x, const int_t<WN, false, D2>& n) {
  if constexpr (detail::both_value<D1, D2>) {
    return detail::value_shl(x, static_cast<std::uint64_t>(std::min<u128>(n.to_bits(), 255)));
  } else {
    return int_t<W, S, traced_domain>::from_node(
        net::builder::current().make(net::op::shl_var, W, S, {detail::node_of(x), detail::node_of(n)}));
  }
}
template <int W, bool S, class D1, int WN, class D2>
constexpr auto operator>>(const int_t<W, S, D1>& x, const int_t<WN, false, D2>& n) {
  if constexpr (detail::both_value<D1, D2>) {
    return detail::value_shr(x, static_cast<std::uint64_t>(std::min<u128>(n.to_bits(), 255)));
  } else {
    return int_t<W, S, traced_domain>::from_node(
        net::builder::current().make(net::op::shr_var, W, S, {detail::node_of(x), detail::node_of(n)}));
  }
}

template <int W, bool S, class D, class N>
constexpr int_t<W, S, D>& operator<<=(int_t<W, S, D>& x, const N& n) {
  return x = (x << n);
}
template <int W, bool S, class D, class N>
constexpr int_t<W, S, D>& operator>>=(int_t<W, S, D>& x, const N& n) {
  return x = (x >> n);
}

// ---- comparisons: exact across widths and signedness ----

namespace detail {

inline constexpr std::uint32_t none_node = 0xffffffffu;

enum class relation { eq, ne, lt, le, gt, ge };

template <relation R, class T>
constexpr bool apply_relation(T a, T b) {
  if constexpr (R == relation::eq) return a == b;
  if constexpr (R == relation::ne) return a != b;
  if constexpr (R == relation::lt) return a < b;
  if constexpr (R == relation::le) return a <= b;
  if constexpr (R == relation::gt) return a > b;
  if constexpr (R == relation::ge) return a >= b;
}

template <relation R, int W1, bool S1, int W2, bool S2>
constexpr bool value_compare(const int_t<W1, S1, value_domain>& a, const int_t<W2, S2, value_domain>& b) {
  if constexpr (S1 == S2) {
    using C = storage_t<std::max(W1, W2), S1>;
    return apply_relation<R>(static_cast<C>(a.raw()), static_cast<C>(b.raw()));
  } else {
    constexpr int cw = rules::common_width(W1, S1, W2, S2);
    if constexpr (cw <= 128) {
      using C = storage_t<cw, true>;
      return apply_relation<R>(static_cast<C>(a.raw()), static_cast<C>(b.raw()));
    } else {
      // A 128-bit unsigned against a signed value: order the signs first.
      const i128 s = static_cast<i128>(S1 ? a.raw() : b.raw());
      const u128 u = static_cast<u128>(S1 ? b.raw() : a.raw());
      const int sign_order = s < 0 ? -1 : (static_cast<u128>(s) < u ? -1 : (static_cast<u128>(s) == u ? 0 : 1));
      const int order = S1 ? sign_order : -sign_order;  // order of a relative to b
      return apply_relation<R>(order, 0);
    }
  }
}

template <relation R, int W1, bool S1, class D1, int W2, bool S2, class D2>
int_t<1, false, traced_domain> traced_compare(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  constexpr bool S = S1 || S2;
  constexpr int W = (S1 == S2) ? std::max(W1, W2) : rules::common_width(W1, S1, W2, S2);
  auto& bld = net::builder::current();
  if constexpr (W > max_width) {
    // uint<128> against a signed value: a negative signed side decides alone; otherwise
    // compare as 128-bit unsigned numbers.
    const bool a_unsigned = !S1;
    const std::uint32_t u = a_unsigned ? operand<128, false>(a) : operand<128, false>(b);
    const std::uint32_t s = a_unsigned ? node_of(b) : node_of(a);
    const int ws = bld.at(s).width;
    const std::uint32_t negative = bld.make(net::op::lt, 1, false, {s, bld.constant(ws, true, 0)});
    const std::uint32_t s_bits = bld.resize(s, 128, false);
    // The relation seen from the unsigned side: u R' s.
    relation r = R;
    if (!a_unsigned) {
      if constexpr (R == relation::lt) r = relation::gt;
      if constexpr (R == relation::le) r = relation::ge;
      if constexpr (R == relation::gt) r = relation::lt;
      if constexpr (R == relation::ge) r = relation::le;
    }
    std::uint32_t base = none_node;
    bool negative_makes_true = false;
    switch (r) {
      case relation::eq: base = bld.make(net::op::eq, 1, false, {u, s_bits}); break;
      case relation::ne: base = bld.make(net::op::ne, 1, false, {u, s_bits}); negative_makes_true = true; break;
      case relation::lt: base = bld.make(net::op::lt, 1, false, {u, s_bits}); break;
      case relation::le: base = bld.make(net::op::le, 1, false, {u, s_bits}); break;
      case relation::gt: base = bld.make(net::op::lt, 1, false, {s_bits, u}); negative_makes_true = true; break;
      case relation::ge: base = bld.make(net::op::le, 1, false, {s_bits, u}); negative_makes_true = true; break;
    }
    const std::uint32_t result = negative_makes_true ? bld.make(net::op::bit_or, 1, false, {negative, base})
                                                     : bld.logic_and(bld.logic_not(negative), base);
    return int_t<1, false, traced_domain>::from_node(result);
  }
  std::uint32_t x = operand<std::min(W, max_width), S>(a);
  std::uint32_t y = operand<std::min(W, max_width), S>(b);
  net::op kind = net::op::eq;
  if constexpr (R == relation::eq) kind = net::op::eq;
  if constexpr (R == relation::ne) kind = net::op::ne;
  if constexpr (R == relation::lt) kind = net::op::lt;
  if constexpr (R == relation::le) kind = net::op::le;
  if constexpr (R == relation::gt || R == relation::ge) {
    std::swap(x, y);
    kind = (R == relation::gt) ? net::op::lt : net::op::le;
  }
  return int_t<1, false, traced_domain>::from_node(bld.make(kind, 1, false, {x, y}));
}

template <relation R, int W1, bool S1, class D1, int W2, bool S2, class D2>
constexpr auto compare(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  if constexpr (both_value<D1, D2>) {
    return int_t<1, false, value_domain>::from_raw(value_compare<R>(a, b) ? 1 : 0);
  } else {
    return traced_compare<R>(a, b);
  }
}

}  // namespace detail

#define HLS_COMPARISON(OP, REL)                                                          \
  template <int W1, bool S1, class D1, int W2, bool S2, class D2>                        \
  constexpr auto operator OP(const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {   \
    return detail::compare<detail::relation::REL>(a, b);                                 \
  }                                                                                      \
  HLS_CONSTANT_OPERANDS(OP)

HLS_COMPARISON(==, eq)
HLS_COMPARISON(!=, ne)
HLS_COMPARISON(<, lt)
HLS_COMPARISON(<=, le)
HLS_COMPARISON(>, gt)
HLS_COMPARISON(>=, ge)
#undef HLS_COMPARISON

// A register against a state of its state machine: state == phase::idle.
template <int W, bool S, class D, state_enum E>
constexpr auto operator==(const int_t<W, S, D>& a, E e) {
  return a == int_t<W, S, D>(e);
}
template <int W, bool S, class D, state_enum E>
constexpr auto operator!=(const int_t<W, S, D>& a, E e) {
  return a != int_t<W, S, D>(e);
}

}  // namespace hls
