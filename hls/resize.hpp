// Explicit conversions that may lose a value: quantisation of fraction bits and overflow policy.
//
//   hls::resize<hls::sfixed<12, 4>, hls::quant::round_even, hls::overflow::saturate>(x)
//   hls::wrap<hls::uint<8>>(x)      (truncate, wrap)
//   hls::saturate<hls::sint<8>>(x)  (truncate, saturate)
//
// The target names a shape; the result takes the domain of x. The conversion is written
// with the operators of both domains, so the hardware is exactly the simulated arithmetic.
#pragma once

#include <cmath>
#include <stdexcept>

#include "hls/number_base.hpp"

namespace hls {

enum class quant {
  truncate,       // toward minus infinity (drop the bits), ac_fixed AC_TRN
  round_half_up,  // to nearest, ties toward plus infinity, AC_RND
  round_even,     // to nearest, ties to even, AC_RND_CONV
};
enum class overflow {
  wrap,      // keep the low bits, AC_WRAP
  saturate,  // clamp to the nearest representable value, AC_SAT
};

namespace detail {

template <class T>
struct shape;
template <int W, bool S, class D>
struct shape<int_t<W, S, D>> {
  static constexpr int width = W, frac = 0;
  static constexpr bool is_signed = S;
  template <class D2>
  using in = int_t<W, S, D2>;
};
template <int W, int I, bool S, class D>
struct shape<fixed_t<W, I, S, D>> {
  static constexpr int width = W, frac = W - I;
  static constexpr bool is_signed = S;
  template <class D2>
  using in = fixed_t<W, I, S, D2>;
};

template <class X>
constexpr auto raw_of(const X& x) {
  if constexpr (is_fixed<X>::value) return x.raw_int();
  else return x;
}

// Integer with K fewer fraction bits, rounded by Q; exact. Rounding adds a carry to the
// truncated value instead of adding half an LSB first, so nothing grows past W + 1 bits:
// half up rounds up when the first dropped bit is set; to even, when it is set and either
// a lower dropped bit is set or the kept LSB is odd.
template <int K, quant Q, int W, bool S, class D>
constexpr auto quantise(const int_t<W, S, D>& r) {
  if constexpr (K <= 0) {
    return scale_up<-K>(r);
  } else {
    constexpr int WR = std::max(W, K + 1);
    const int_t<WR, S, D> x = r;
    const auto kept_bits = bits<WR - 1, K>(x);
    const auto kept = [&] {
      if constexpr (S) return as_signed(kept_bits);
      else return kept_bits;
    }();
    if constexpr (Q == quant::truncate) {
      return kept;
    } else {
      const auto first_dropped = bit<K - 1>(x);
      if constexpr (Q == quant::round_half_up) {
        return kept + first_dropped;
      } else {
        const auto odd = bit<K>(x);
        if constexpr (K == 1) {
          return kept + (first_dropped & odd);
        } else {
          return kept + (first_dropped & (or_reduce(bits<K - 2, 0>(x)) | odd));
        }
      }
    }
  }
}

// Out of line and cold, so that the compiler branches to it instead of selecting with a
// conditional move on the data path.
template <int W, bool S>
[[gnu::cold, gnu::noinline]] int_t<W, S, value_domain> wrap_slow(std::uint64_t raw) {
  return int_t<W, S, value_domain>::from_bits(static_cast<u128>(raw));
}

template <int W, bool S, overflow O, int WQ, bool SQ, class D>
constexpr int_t<W, S, D> fit(const int_t<WQ, SQ, D>& q) {
  using T = int_t<W, S, D>;
  if constexpr (rules::lossless(WQ, SQ, W, S)) {
    return q;
  } else if constexpr (O == overflow::wrap) {
    if constexpr (std::is_same_v<D, value_domain> && WQ <= 64 && W < 64) {
      // Test "already in range" beside the data path and wrap only on a real overflow: an
      // accumulator's loop-carried chain is then one add, not an add and a shift pair.
      using St = typename int_t<W, S, value_domain>::storage;
      const auto raw = static_cast<std::uint64_t>(q.raw());
      const std::uint64_t biased = S ? raw + (std::uint64_t{1} << (W - 1)) : raw;
      if (biased < (std::uint64_t{1} << W)) [[likely]] return T::from_raw(static_cast<St>(q.raw()));
      return wrap_slow<W, S>(raw);
    } else if constexpr (std::is_same_v<D, value_domain>) {
      return T::from_bits(static_cast<u128>(q.raw()));
    } else {
      return T::from_node(net::builder::current().resize(q.node(), W, S));
    }
  } else {
    const auto lo = int_t<W, S, value_domain>::min();
    const auto hi = int_t<W, S, value_domain>::max();
    const auto wrapped = fit<W, S, overflow::wrap>(q);
    constexpr bool can_exceed_max = SQ ? (WQ - 1 > W - (S ? 1 : 0)) : (WQ > W - (S ? 1 : 0));
    constexpr bool can_go_below_min = SQ && (!S || WQ > W);
    if constexpr (std::is_same_v<D, value_domain>) {
      if (can_exceed_max && q > hi) return hi;
      if (can_go_below_min && q < lo) return lo;
      return wrapped;
    } else {
      // Out of range is a test of the bits above the target's (not a comparison against
      // its limits): OR and AND trees, not carry chains, on the data path.
      constexpr int top = W - (S ? 1 : 0);  // the lowest bit that must be 0 (or all 1s when negative)
      T r = wrapped;
      if constexpr (can_go_below_min) {
        const auto negative = bit<WQ - 1>(q);
        if constexpr (S) r = T(select(negative & !and_reduce(bits<WQ - 1, top>(q)), lo, r));
        else r = T(select(negative, lo, r));
      }
      if constexpr (can_exceed_max) {
        if constexpr (SQ) r = T(select(!bit<WQ - 1>(q) & or_reduce(bits<WQ - 2, top>(q)), hi, r));
        else r = T(select(or_reduce(bits<WQ - 1, top>(q)), hi, r));
      }
      return r;
    }
  }
}

}  // namespace detail

template <class T, quant Q, overflow O, class X>
constexpr auto resize(const X& x0) {
  static_assert(is_number_v<X>, "hls::resize: the argument must be an integer or fixed-point value");
  const number_base_t<X>& x = x0;
  using D = typename number_base_t<X>::domain;
  using target = detail::shape<number_base_t<T>>;
  using source = detail::shape<number_base_t<X>>;
  const auto q = detail::quantise<source::frac - target::frac, Q>(detail::raw_of(x));
  const auto r = detail::fit<target::width, target::is_signed, O>(q);
  using R = typename target::template in<D>;
  if constexpr (is_fixed<R>::value) return R::from_raw_int(r);
  else return R(r);
}

template <class T, class X>
constexpr auto wrap(const X& x) {
  return resize<T, quant::truncate, overflow::wrap>(x);
}
template <class T, class X>
constexpr auto saturate(const X& x) {
  return resize<T, quant::truncate, overflow::saturate>(x);
}

// ---- raw integers ----
// Where a datapath steps a fixed-point value bit by bit (a shared multiplier's operands, a
// bank word, an exact quotient of two values of one format), it works on the raw integer.

// The raw integer of a fixed-point value (value * 2^F); an integer is its own.
template <class X>
constexpr auto raw(const X& x0) {
  static_assert(is_number_v<X>, "hls::raw: the argument must be an integer or fixed-point value");
  const number_base_t<X>& x = x0;
  return detail::raw_of(x);
}

// A value of T's shape whose raw integer is the low bits of r (as wrap<T> for an integer T);
// the result takes the domain of r.
template <class T, class R>
constexpr auto from_raw(const R& r) {
  using D = typename number_base_t<R>::domain;
  using target = detail::shape<number_base_t<T>>;
  const auto bits = wrap<int_t<target::width, target::is_signed>>(raw(r));
  using Out = typename target::template in<D>;
  if constexpr (is_fixed<Out>::value) return Out::from_raw_int(bits);
  else return bits;
}

// floor(x) as an integer of x's width: the raw integer shifted right by the fraction bits.
template <class X>
constexpr auto floor_int(const X& x0) {
  static_assert(is_number_v<X>, "hls::floor_int: the argument must be an integer or fixed-point value");
  const number_base_t<X>& x = x0;
  if constexpr (is_fixed<number_base_t<X>>::value) {
    constexpr int F = number_base_t<X>::frac_bits;
    static_assert(F >= 0, "hls::floor_int: a format with negative fraction bits has no fraction to drop");
    if constexpr (F == 0) return x.raw_int();
    else return x.raw_int() >> F;
  } else {
    return x;
  }
}

// Bits H..L of x, bit 0 the units (negative indices: fraction bits): bits<H + F, L + F> of the
// raw integer, a slice and no shift.
template <int H, int L, class X>
constexpr auto integer_bits(const X& x0) {
  static_assert(is_number_v<X>, "hls::integer_bits: the argument must be an integer or fixed-point value");
  constexpr int F = detail::shape<number_base_t<X>>::frac;
  static_assert(L + F >= 0, "hls::integer_bits: the bits must lie in the value");
  return bits<H + F, L + F>(raw(x0));
}

// A host number in a fixed-point or integer type of the value domain.
template <class T, quant Q, overflow O>
T from_double(double v) {
  using target = detail::shape<T>;
  if (!std::isfinite(v)) throw std::domain_error("hls: from_double of a non-finite value");
  const double scaled = std::ldexp(v, target::frac);
  double q = scaled;
  if (std::fabs(scaled) < 0x1p52) {  // larger doubles are integers already
    if constexpr (Q == quant::truncate) q = std::floor(scaled);
    if constexpr (Q == quant::round_half_up) q = std::floor(scaled + 0.5);
    if constexpr (Q == quant::round_even) q = std::nearbyint(scaled);
  }
  using R = int_t<target::width, target::is_signed, value_domain>;
  const double lo = static_cast<double>(detail::min_value<target::width, target::is_signed>());
  const double hi = static_cast<double>(detail::max_value<target::width, target::is_signed>());
  R r;
  if constexpr (O == overflow::saturate) {
    if (q <= lo) r = R::min();
    else if (q >= hi) r = R::max();
    else r = R::from_bits(static_cast<u128>(static_cast<i128>(q)));
  } else {
    const double modulus = std::ldexp(1.0, target::width);
    double m = std::fmod(q, modulus);
    if (m < 0) m += modulus;
    r = R::from_bits(static_cast<u128>(m >= 0x1p127 ? static_cast<u128>(m - 0x1p127) + (u128{1} << 127)
                                                     : static_cast<u128>(static_cast<i128>(m))));
  }
  if constexpr (is_fixed<T>::value) return T::from_raw_int(r);
  else return r;
}

}  // namespace hls
