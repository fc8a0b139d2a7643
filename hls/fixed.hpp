// Fixed-point numbers of both domains: a W-bit integer with I integer bits (ac_fixed layout).
//
// The value is raw * 2^(I - W); F = W - I fraction bits. I may be negative or exceed W.
// Arithmetic grows exactly as ac_fixed does; narrowing goes through hls::resize.
#pragma once

#include <cmath>
#include <string>

#include "hls/control.hpp"

namespace hls {

template <int W, int I, bool S, class D = value_domain>
class fixed_t;

template <int W, int I, class D = value_domain>
using ufixed = fixed_t<W, I, false, D>;
template <int W, int I, class D = value_domain>
using sfixed = fixed_t<W, I, true, D>;

template <class T>
struct is_fixed : std::false_type {};
template <int W, int I, bool S, class D>
struct is_fixed<fixed_t<W, I, S, D>> : std::true_type {};

namespace rules {
// Every value of fixed<W2,I2,S2> is a value of fixed<W,I,S>.
constexpr bool fixed_lossless(int w2, int i2, bool s2, int w, int i, bool s) {
  if (s2 && !s) return false;
  const int f2 = w2 - i2, f = w - i;
  return f >= f2 && i >= i2 + ((s && !s2) ? 1 : 0);
}
}  // namespace rules

namespace detail {

// x * 2^K exactly, K >= 0: the width grows by K.
template <int K, int W, bool S, class D>
constexpr int_t<W + K, S, D> scale_up(const int_t<W, S, D>& x) {
  static_assert(K >= 0);
  if constexpr (K == 0) {
    return x;
  } else if constexpr (std::is_same_v<D, value_domain>) {
    using R = int_t<W + K, S, value_domain>;
    using St = typename R::storage;
    using U = typename unsigned_of<St>::type;
    return R::from_raw(static_cast<St>(static_cast<U>(static_cast<St>(x.raw())) << K));
  } else {
    auto& b = net::builder::current();
    return int_t<W + K, S, D>::from_node(b.make(net::op::shl, W + K, S, {b.resize(x.node(), W + K, S)}, K));
  }
}

}  // namespace detail

// The fixed-point notation of a format: S<integer bits after the sign>.<fraction bits>.
inline std::string fixed_notation(int width, int frac, bool is_signed) {
  const int int_bits = width - frac;
  return (is_signed ? "S" : "U") + std::to_string(is_signed ? int_bits - 1 : int_bits) + "." + std::to_string(frac);
}

template <int W, int I, bool S, class D>
class fixed_t {
 public:
  using domain = D;
  using raw_type = int_t<W, S, D>;
  static constexpr int width = W;
  static constexpr int int_bits = I;
  static constexpr int frac_bits = W - I;
  static constexpr bool is_signed = S;

  constexpr fixed_t() = default;

  static constexpr fixed_t from_raw_int(const raw_type& r) {
    fixed_t f;
    f.raw_ = r;
    if constexpr (!std::is_same_v<D, value_domain> && frac_bits != 0) {
      // The netlist learns the format, for the comments of the value's declaration.
      if (!r.is_lazy_zero()) net::builder::current().note_fraction(r.node(), frac_bits);
    }
    return f;
  }
  template <class R>
  static constexpr fixed_t from_raw_int(const R& r) {
    return from_raw_int(raw_type(r));
  }

  constexpr const raw_type& raw_int() const { return raw_; }
  constexpr raw_type& raw_int() { return raw_; }

  // Widening from fixed or integer values is implicit.
  template <int W2, int I2, bool S2, class D2>
    requires(rules::fixed_lossless(W2, I2, S2, W, I, S))
  constexpr fixed_t(const fixed_t<W2, I2, S2, D2>& o)
      : raw_(detail::scale_up<frac_bits - (W2 - I2)>(o.raw_int())) {}
  template <int W2, bool S2, class D2>
    requires(rules::fixed_lossless(W2, W2, S2, W, I, S))
  constexpr fixed_t(const int_t<W2, S2, D2>& o) : raw_(detail::scale_up<frac_bits>(o)) {}
  // Deleted (see value_int.hpp): the traits tell the truth, the rule shows where declared.
  template <int W2, int I2, bool S2, class D2>
    requires(!rules::fixed_lossless(W2, I2, S2, W, I, S))
  explicit fixed_t(const fixed_t<W2, I2, S2, D2>&) = delete;  // hls: implicit fixed-point conversion could lose a value: write hls::resize<T, hls::quant::..., hls::overflow::...>(x)
  template <int W2, bool S2, class D2>
    requires(!rules::fixed_lossless(W2, W2, S2, W, I, S))
  explicit fixed_t(const int_t<W2, S2, D2>&) = delete;  // hls: implicit fixed-point conversion could lose a value: write hls::resize<T, hls::quant::..., hls::overflow::...>(x)
  template <int W2, int I2, bool S2, class D2>
    requires(!rules::fixed_lossless(W2, I2, S2, W, I, S))
  fixed_t& operator=(const fixed_t<W2, I2, S2, D2>&) = delete;  // hls: implicit fixed-point conversion could lose a value: write hls::resize<T, hls::quant::..., hls::overflow::...>(x)
  template <int W2, bool S2, class D2>
    requires(!rules::fixed_lossless(W2, W2, S2, W, I, S))
  fixed_t& operator=(const int_t<W2, S2, D2>&) = delete;  // hls: implicit fixed-point conversion could lose a value: write hls::resize<T, hls::quant::..., hls::overflow::...>(x)
  template <long long V>
  constexpr fixed_t(constant<V> c) : fixed_t(typename constant<V>::template as<D>(c)) {}

  constexpr double to_double() const
    requires std::is_same_v<D, value_domain>
  {
    return std::ldexp(static_cast<double>(raw_.raw()), -frac_bits);
  }

  // The fixed-point notation of this type: S<integer bits after the sign>.<fraction bits>.
  static std::string notation() { return fixed_notation(W, frac_bits, S); }

 private:
  raw_type raw_{};
};

// ---- arithmetic ----

namespace detail {
template <class T>
struct fixed_view;  // integer types seen as fixed<W, W>
template <int W, int I, bool S, class D>
struct fixed_view<fixed_t<W, I, S, D>> {
  using type = fixed_t<W, I, S, D>;
};
template <int W, bool S, class D>
struct fixed_view<int_t<W, S, D>> {
  using type = fixed_t<W, W, S, D>;
};
template <long long V>
struct fixed_view<constant<V>> {
  using type = fixed_t<constant<V>::width, constant<V>::width, constant<V>::is_signed, value_domain>;
};

template <class A, class B>
concept fixed_operands = (is_fixed<A>::value || is_fixed<B>::value) &&
                         (is_fixed<A>::value || is_int<A>::value || is_constant<A>::value) &&
                         (is_fixed<B>::value || is_int<B>::value || is_constant<B>::value);

template <class T>
constexpr auto as_fixed(const T& x) {
  if constexpr (is_fixed<T>::value) return x;
  else if constexpr (is_constant<T>::value) return typename fixed_view<T>::type(typename T::template as<value_domain>(x));
  else return typename fixed_view<T>::type(x);
}

// Raw integers of a and b aligned to the larger number of fraction bits.
template <class A, class B>
constexpr auto aligned(const A& a, const B& b) {
  constexpr int F = std::max(A::frac_bits, B::frac_bits);
  return std::pair{scale_up<F - A::frac_bits>(a.raw_int()), scale_up<F - B::frac_bits>(b.raw_int())};
}

template <int F, class R>
constexpr auto fixed_from(const R& raw) {
  return fixed_t<R::width, R::width - F, R::is_signed, typename R::domain>::from_raw_int(raw);
}
}  // namespace detail

template <class A, class B>
  requires detail::fixed_operands<A, B>
constexpr auto operator+(const A& a0, const B& b0) {
  const auto a = detail::as_fixed(a0);
  const auto b = detail::as_fixed(b0);
  auto [x, y] = detail::aligned(a, b);
  return detail::fixed_from<std::max(decltype(a)::frac_bits, decltype(b)::frac_bits)>(x + y);
}

template <class A, class B>
  requires detail::fixed_operands<A, B>
constexpr auto operator-(const A& a0, const B& b0) {
  const auto a = detail::as_fixed(a0);
  const auto b = detail::as_fixed(b0);
  auto [x, y] = detail::aligned(a, b);
  return detail::fixed_from<std::max(decltype(a)::frac_bits, decltype(b)::frac_bits)>(x - y);
}

template <class A, class B>
  requires detail::fixed_operands<A, B>
constexpr auto operator*(const A& a0, const B& b0) {
  const auto a = detail::as_fixed(a0);
  const auto b = detail::as_fixed(b0);
  return detail::fixed_from<decltype(a)::frac_bits + decltype(b)::frac_bits>(a.raw_int() * b.raw_int());
}

template <int W, int I, bool S, class D>
constexpr auto operator-(const fixed_t<W, I, S, D>& a) {
  return detail::fixed_from<W - I>(-a.raw_int());
}

// Shifts move the bits and keep the format (as ac_fixed).
template <int W, int I, bool S, class D, class N>
constexpr fixed_t<W, I, S, D> operator<<(const fixed_t<W, I, S, D>& a, const N& n) {
  return fixed_t<W, I, S, D>::from_raw_int(a.raw_int() << n);
}
template <int W, int I, bool S, class D, class N>
constexpr fixed_t<W, I, S, D> operator>>(const fixed_t<W, I, S, D>& a, const N& n) {
  return fixed_t<W, I, S, D>::from_raw_int(a.raw_int() >> n);
}

#define HLS_FIXED_COMPARISON(OP)                      \
  template <class A, class B>                         \
    requires detail::fixed_operands<A, B>             \
  constexpr auto operator OP(const A& a0, const B& b0) { \
    auto [x, y] = detail::aligned(detail::as_fixed(a0), detail::as_fixed(b0)); \
    return x OP y;                                    \
  }
HLS_FIXED_COMPARISON(==)
HLS_FIXED_COMPARISON(!=)
HLS_FIXED_COMPARISON(<)
HLS_FIXED_COMPARISON(<=)
HLS_FIXED_COMPARISON(>)
HLS_FIXED_COMPARISON(>=)
#undef HLS_FIXED_COMPARISON

template <class DC, class A, class B>
  requires detail::fixed_operands<A, B>
constexpr auto select(const int_t<1, false, DC>& c, const A& a0, const B& b0) {
  const auto a = detail::as_fixed(a0);
  const auto b = detail::as_fixed(b0);
  auto [x, y] = detail::aligned(a, b);
  return detail::fixed_from<std::max(decltype(a)::frac_bits, decltype(b)::frac_bits)>(select(c, x, y));
}

}  // namespace hls
