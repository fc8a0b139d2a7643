// Declarations shared by both domains: the integer template, its aliases, domain tags, traits.
#pragma once

#include <cstdint>
#include <type_traits>

#include "hls/width_rules.hpp"

namespace hls {

// The two domains a datapath is instantiated in: native values (simulation) and
// traced values that record a netlist (generation).
struct value_domain {};
struct traced_domain {};

template <class D>
inline constexpr bool is_domain = std::is_same_v<D, value_domain> || std::is_same_v<D, traced_domain>;

// W-bit integer of signedness S in domain D. Specialised in value_int.hpp and traced_int.hpp.
template <int W, bool S, class D = value_domain>
class int_t;

template <int W, class D = value_domain>
using uint = int_t<W, false, D>;
template <int W, class D = value_domain>
using sint = int_t<W, true, D>;
template <class D = value_domain>
using bit_t = int_t<1, false, D>;

using u128 = unsigned __int128;
using i128 = __int128;

template <class T>
struct is_int : std::false_type {};
template <int W, bool S, class D>
struct is_int<int_t<W, S, D>> : std::true_type {};

// A dependent false, so that a static_assert fires only when its template is used.
template <class...>
inline constexpr bool always_false = false;
template <auto...>
inline constexpr bool always_false_v = false;

// Width check with a readable message; instantiated by every int_t specialisation.
template <int W>
struct checked_width {
  static_assert(W >= 1, "hls: integer width must be at least 1 bit");
  static_assert(W <= max_width, "hls: integer width must be at most 128 bits (hls::max_width)");
  static constexpr int value = W;
};

// A compile-time constant of the smallest width that holds V exactly. It combines with
// integers of either domain, so a datapath can write `x + 1_c` in both.
template <long long V>
struct constant {
  static constexpr long long value = V;
  static constexpr bool is_signed = V < 0;
  static constexpr int width = rules::bits_for_constant(V);
  template <class D>
  using as = int_t<width, is_signed, D>;
};

template <class T>
struct is_constant : std::false_type {};
template <long long V>
struct is_constant<constant<V>> : std::true_type {};

namespace detail {
constexpr long long parse_decimal(const char* digits) {
  long long v = 0;
  for (; *digits; ++digits) {
    if (*digits == '\'') continue;
    v = v * 10 + (*digits - '0');
  }
  return v;
}
template <char... Cs>
constexpr long long parse_literal() {
  constexpr char text[] = {Cs..., '\0'};
  if constexpr (sizeof...(Cs) > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    long long v = 0;
    for (int i = 2; text[i]; ++i) {
      const char c = text[i];
      if (c == '\'') continue;
      const int d = (c >= '0' && c <= '9') ? c - '0' : (c >= 'a' && c <= 'f') ? c - 'a' + 10 : c - 'A' + 10;
      v = v * 16 + d;
    }
    return v;
  } else if constexpr (sizeof...(Cs) > 2 && text[0] == '0' && (text[1] == 'b' || text[1] == 'B')) {
    long long v = 0;
    for (int i = 2; text[i]; ++i) {
      if (text[i] == '\'') continue;
      v = v * 2 + (text[i] - '0');
    }
    return v;
  } else {
    return parse_decimal(text);
  }
}
}  // namespace detail

namespace literals {
// 5_c is hls::constant<5>; negative constants are written -5_c.
template <char... Cs>
constexpr constant<detail::parse_literal<Cs...>()> operator""_c() {
  return {};
}
}  // namespace literals

template <long long V>
constexpr constant<-V> operator-(constant<V>) {
  return {};
}

}  // namespace hls
