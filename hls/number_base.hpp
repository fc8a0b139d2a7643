// The number (int_t or fixed_t) that a port, register or other wrapper derives from.
#pragma once

#include <type_traits>

#include "hls/fixed.hpp"

namespace hls {

namespace detail {
template <int W, bool S, class D>
int_t<W, S, D> base_number(const int_t<W, S, D>*);
template <int W, int I, bool S, class D>
fixed_t<W, I, S, D> base_number(const fixed_t<W, I, S, D>*);
void base_number(...);
}  // namespace detail

template <class T>
using number_base_t = decltype(detail::base_number(static_cast<const std::remove_cvref_t<T>*>(nullptr)));

template <class T>
inline constexpr bool is_number_v = !std::is_void_v<number_base_t<T>>;

template <class T>
  requires is_number_v<T>
constexpr const number_base_t<T>& as_number(const T& x) {
  return x;
}
template <class T>
  requires is_number_v<T>
constexpr number_base_t<T>& as_number(T& x) {
  return x;
}

}  // namespace hls
