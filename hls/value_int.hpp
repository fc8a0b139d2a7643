// The value domain's integer: a native word holding W bits, canonically sign- or zero-extended.
#pragma once

#include <concepts>
#include <limits>
#include <stdexcept>
#include <string>

#include "hls/int_fwd.hpp"
#include "hls/state_enum.hpp"

namespace hls {

namespace detail {

template <class T>
struct unsigned_of;
template <>
struct unsigned_of<std::int64_t> { using type = std::uint64_t; };
template <>
struct unsigned_of<std::uint64_t> { using type = std::uint64_t; };
template <>
struct unsigned_of<i128> { using type = u128; };
template <>
struct unsigned_of<u128> { using type = u128; };

// One native word up to 64 bits, two above; the invariant is that bits above W copy
// bit W-1 (signed) or are zero (unsigned), so widening needs no work at all.
template <int W, bool S>
using storage_t = std::conditional_t<(W <= 64), std::conditional_t<S, std::int64_t, std::uint64_t>,
                                     std::conditional_t<S, i128, u128>>;

template <int W, bool S, class R>
constexpr storage_t<W, S> canonical(R raw) {
  using St = storage_t<W, S>;
  using U = typename unsigned_of<St>::type;
  constexpr int bits = static_cast<int>(sizeof(St) * 8);
  const U u = static_cast<U>(raw);
  if constexpr (W == bits) {
    return static_cast<St>(u);
  } else if constexpr (S) {
    return static_cast<St>(static_cast<St>(u << (bits - W)) >> (bits - W));
  } else {
    return static_cast<St>(u & ((U{1} << W) - 1));
  }
}

template <int W, bool S>
constexpr i128 min_value() {
  if constexpr (!S) return 0;
  else if constexpr (W == 128) return static_cast<i128>(u128{1} << 127);
  else return -(static_cast<i128>(1) << (W - 1));
}
template <int W, bool S>
constexpr u128 max_value() {
  if constexpr (S) return (u128{1} << (W - 1)) - 1;
  else if constexpr (W == 128) return ~u128{0};
  else return (u128{1} << W) - 1;
}

template <int W, bool S, std::integral T>
constexpr bool fits(T x) {
  if constexpr (std::is_signed_v<T>) {
    if (x < 0) return S && static_cast<i128>(x) >= min_value<W, S>();
  }
  return static_cast<u128>(x) <= max_value<W, S>();
}

// Out of line and cold, so that the checked constructor stays small enough to inline.
[[noreturn, gnu::cold, gnu::noinline]] inline void throw_does_not_fit(long long x, int w, bool s) {
  throw std::out_of_range("hls: " + std::to_string(x) + " does not fit " + (s ? "sint<" : "uint<") + std::to_string(w) + ">");
}

[[noreturn, gnu::cold, gnu::noinline]] inline void throw_bit_index_out_of_range() {
  throw std::out_of_range("hls: bit index out of range");
}

}  // namespace detail

template <int W, bool S>
class int_t<W, S, value_domain> {
  static_assert(checked_width<W>::value == W);

 public:
  using storage = detail::storage_t<W, S>;
  using domain = value_domain;
  static constexpr int width = W;
  static constexpr bool is_signed = S;

  constexpr int_t() = default;

  // Widening is implicit: every value of the source is kept.
  template <int W2, bool S2>
    requires(rules::lossless(W2, S2, W, S))
  constexpr int_t(int_t<W2, S2, value_domain> other) : v_(static_cast<storage>(other.raw())) {}

  // A conversion that can lose a value must name its policy. Deleted, not failing in its
  // body, so that the traits tell the truth (is_convertible, is_constructible and
  // is_assignable are false) and overload resolution picks a lossless overload; the
  // compiler's "declared here" shows the rule on the deleted declaration's line.
  template <int W2, bool S2>
    requires(!rules::lossless(W2, S2, W, S))
  explicit int_t(int_t<W2, S2, value_domain>) = delete;  // hls: implicit conversion could lose a value (narrower, or signed to unsigned): write hls::wrap<T>(x), hls::saturate<T>(x) or hls::resize<T, quantisation, overflow>(x)
  template <int W2, bool S2>
    requires(!rules::lossless(W2, S2, W, S))
  int_t& operator=(int_t<W2, S2, value_domain>) = delete;  // hls: implicit conversion could lose a value (narrower, or signed to unsigned): write hls::wrap<T>(x), hls::saturate<T>(x) or hls::resize<T, quantisation, overflow>(x)

  template <long long V>
  constexpr int_t(constant<V>) : v_(static_cast<storage>(V)) {
    static_assert(detail::fits<W, S>(V), "hls: the constant does not fit this integer type");
  }

  // A state of a state machine (state_enum.hpp); the type must hold every state.
  template <state_enum E>
  constexpr int_t(E e) : v_(static_cast<storage>(static_cast<int>(e))) {
    static_assert(holds_states<W, S, E>(), "hls: this integer type cannot hold every state of the enum");
  }

  // From a native integer: explicit, and checked, because a host value out of range
  // is a caller's bug that must not be wrapped silently.
  template <std::integral T>
  explicit constexpr int_t(T x) : v_(static_cast<storage>(x)) {
    if (!detail::fits<W, S>(x)) [[unlikely]] detail::throw_does_not_fit(static_cast<long long>(x), W, S);
  }

  // Raw bits, wrapped to W bits: the door for harnesses and memories.
  static constexpr int_t from_bits(u128 bits) {
    int_t r;
    r.v_ = detail::canonical<W, S>(bits);
    return r;
  }
  // A storage word already in canonical form (no check): used by the operators.
  static constexpr int_t from_raw(storage raw) {
    int_t r;
    r.v_ = raw;
    return r;
  }

  constexpr storage raw() const { return v_; }
  // The W bits as an unsigned number.
  constexpr u128 to_bits() const { return static_cast<u128>(v_) & detail::max_value<W, false>(); }
  constexpr std::uint64_t to_uint64() const { return static_cast<std::uint64_t>(v_); }
  constexpr std::int64_t to_int64() const { return static_cast<std::int64_t>(v_); }
  constexpr double to_double() const { return static_cast<double>(v_); }

  // Only a single bit tests as a condition, as in hardware.
  constexpr explicit operator bool() const
    requires(W == 1)
  {
    return v_ != 0;
  }

  // Compile-time slice [Hi:Lo], unsigned.
  template <int Hi, int Lo>
  constexpr int_t<Hi - Lo + 1, false, value_domain> bits() const {
    static_assert(0 <= Lo && Lo <= Hi && Hi < W, "hls: slice bounds out of range");
    using R = int_t<Hi - Lo + 1, false, value_domain>;
    if constexpr (W <= 64) {
      // One native word: a shift and a mask (the mask vanishes when the slice ends at the top).
      const auto word = static_cast<std::uint64_t>(v_) >> Lo;
      if constexpr (Hi - Lo + 1 == 64) return R::from_raw(word);
      else return R::from_raw(word & ((std::uint64_t{1} << (Hi - Lo + 1)) - 1));
    } else {
      return R::from_bits(static_cast<u128>(v_) >> Lo);
    }
  }
  // Up to 64 bits the shift is of the one native word (a 128-bit shift by a runtime amount is
  // several instructions and a branch).
  template <int I>
  constexpr int_t<1, false, value_domain> bit() const {
    static_assert(0 <= I && I < W, "hls: bit index out of range");
    if constexpr (W <= 64) return int_t<1, false, value_domain>::from_raw((static_cast<std::uint64_t>(v_) >> I) & 1);
    else return int_t<1, false, value_domain>::from_raw(static_cast<std::uint64_t>((static_cast<u128>(v_) >> I) & 1));
  }
  // Runtime bit index (a multiplexer in hardware).
  constexpr int_t<1, false, value_domain> operator[](int i) const {
    if (i < 0 || i >= W) [[unlikely]] detail::throw_bit_index_out_of_range();
    if constexpr (W <= 64) return int_t<1, false, value_domain>::from_raw((static_cast<std::uint64_t>(v_) >> i) & 1);
    else return int_t<1, false, value_domain>::from_raw(static_cast<std::uint64_t>((static_cast<u128>(v_) >> i) & 1));
  }

  static constexpr int_t min() { return from_raw(static_cast<storage>(detail::min_value<W, S>())); }
  static constexpr int_t max() { return from_raw(static_cast<storage>(detail::max_value<W, S>())); }

 private:
  storage v_ = 0;
};

}  // namespace hls
