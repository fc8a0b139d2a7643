// Visits the integer leaves of a port or register type (integers, fixed-point, arrays, tuples,
// and structs that list their fields with HLS_FIELDS), and rebinds such types to a domain.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "hls/number_base.hpp"

// Inside a struct: HLS_FIELDS(x, y, z) makes its fields ports, register bits or pipeline data.
#define HLS_FIELDS(...)                                                       \
  auto hls_fields() { return std::tie(__VA_ARGS__); }                         \
  auto hls_fields() const { return std::tie(__VA_ARGS__); }                   \
  static constexpr std::string_view hls_field_names() { return #__VA_ARGS__; }

namespace hls {

namespace detail {

inline std::vector<std::string> split_field_names(std::string_view names) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : names) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != ' ' && c != '\n' && c != '\t') {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

template <class T>
concept has_fields = requires(T t) { t.hls_fields(); };

template <class T>
struct is_std_array : std::false_type {};
template <class T, std::size_t N>
struct is_std_array<std::array<T, N>> : std::true_type {};
template <class T>
struct is_tuple : std::false_type {};
template <class... Ts>
struct is_tuple<std::tuple<Ts...>> : std::true_type {};

}  // namespace detail

// Format of a leaf for port tables: "sint<18> S17.0", "ufixed<16,8> U8.8".
template <class N>
std::string leaf_format() {
  if constexpr (is_fixed<N>::value) {
    return std::string(N::is_signed ? "sfixed<" : "ufixed<") + std::to_string(N::width) + "," +
           std::to_string(N::int_bits) + "> " + N::notation();
  } else {
    // Appended, not "S" + std::to_string(...): GCC 12 warns falsely (-Wrestrict) on that.
    std::string notation(N::is_signed ? "S" : "U");
    notation += std::to_string(N::is_signed ? N::width - 1 : N::width);
    return std::string(N::is_signed ? "sint<" : "uint<") + std::to_string(N::width) + "> " + notation + ".0";
  }
}

namespace detail {
// f(leaf, suffix, format), or f(leaf, suffix, format, fraction bits) if f takes them.
template <class F, class L>
void visit_leaf(F& f, L& leaf, const std::string& suffix, const std::string& format, int frac) {
  if constexpr (std::is_invocable_v<F&, L&, const std::string&, const std::string&, int>) f(leaf, suffix, format, frac);
  else f(leaf, suffix, format);
}
}  // namespace detail

// f(int_t& leaf, const std::string& suffix, const std::string& format) for every leaf; a
// callback with a fourth parameter (int) also gets the leaf's fraction bits (0: an integer).
template <class T, class F>
void for_each_leaf(T& v, F&& f, const std::string& suffix = "") {
  using U = std::remove_const_t<T>;
  if constexpr (is_number_v<U>) {
    using N = number_base_t<U>;
    auto& n = as_number(v);
    if constexpr (is_fixed<N>::value) {
      detail::visit_leaf(f, n.raw_int(), suffix, leaf_format<N>(), N::frac_bits);
    } else {
      detail::visit_leaf(f, n, suffix, leaf_format<N>(), 0);
    }
  } else if constexpr (detail::is_std_array<U>::value) {
    for (std::size_t i = 0; i < v.size(); ++i) for_each_leaf(v[i], f, suffix + "_" + std::to_string(i));
  } else if constexpr (detail::is_tuple<U>::value) {
    std::size_t i = 0;
    std::apply([&](auto&... e) { ((for_each_leaf(e, f, suffix + "_" + std::to_string(i++))), ...); }, v);
  } else if constexpr (detail::has_fields<U>) {
    const auto names = detail::split_field_names(U::hls_field_names());
    std::size_t i = 0;
    std::apply([&](auto&... e) { ((for_each_leaf(e, f, suffix + "_" + names[i++])), ...); }, v.hls_fields());
  } else {
    static_assert(always_false<U>, "hls: this type is not a number, array, tuple or HLS_FIELDS struct");
  }
}

// f(int_t& leaf) for every leaf, in the same order, without names or formats: for code that
// runs every cycle (packing, copies), where building the names would cost more than the work.
template <class T, class F>
void for_each_leaf_value(T& v, F&& f) {
  using U = std::remove_const_t<T>;
  if constexpr (is_number_v<U>) {
    using N = number_base_t<U>;
    auto& n = as_number(v);
    if constexpr (is_fixed<N>::value) f(n.raw_int());
    else f(n);
  } else if constexpr (detail::is_std_array<U>::value) {
    for (auto& e : v) for_each_leaf_value(e, f);
  } else if constexpr (detail::is_tuple<U>::value) {
    std::apply([&](auto&... e) { (for_each_leaf_value(e, f), ...); }, v);
  } else if constexpr (detail::has_fields<U>) {
    std::apply([&](auto&... e) { (for_each_leaf_value(e, f), ...); }, v.hls_fields());
  } else {
    static_assert(always_false<U>, "hls: this type is not a number, array, tuple or HLS_FIELDS struct");
  }
}

// Value domain: whether two objects of one type hold the same bits in every leaf.
template <class T>
bool same_bits(const T& a, const T& b) {
  if constexpr (is_number_v<T>) {
    using N = number_base_t<T>;
    const auto& x = as_number(a);
    const auto& y = as_number(b);
    if constexpr (is_fixed<N>::value) return x.raw_int().raw() == y.raw_int().raw();
    else return x.raw() == y.raw();
  } else if constexpr (detail::is_std_array<T>::value) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!same_bits(a[i], b[i])) return false;
    }
    return true;
  } else if constexpr (detail::is_tuple<T>::value) {
    return std::apply([&](const auto&... x) { return std::apply([&](const auto&... y) { return (same_bits(x, y) && ...); }, b); }, a);
  } else if constexpr (detail::has_fields<T>) {
    return std::apply([&](const auto&... x) {
      return std::apply([&](const auto&... y) { return (same_bits(x, y) && ...); }, b.hls_fields());
    }, a.hls_fields());
  } else {
    static_assert(always_false<T>, "hls: this type is not a number, array, tuple or HLS_FIELDS struct");
  }
}

// ---- the same type in another domain ----

template <class T, class D>
struct rebind;
template <int W, bool S, class D0, class D>
struct rebind<int_t<W, S, D0>, D> {
  using type = int_t<W, S, D>;
};
template <int W, int I, bool S, class D0, class D>
struct rebind<fixed_t<W, I, S, D0>, D> {
  using type = fixed_t<W, I, S, D>;
};
template <class T, std::size_t N, class D>
struct rebind<std::array<T, N>, D> {
  using type = std::array<typename rebind<T, D>::type, N>;
};
template <class... Ts, class D>
struct rebind<std::tuple<Ts...>, D> {
  using type = std::tuple<typename rebind<Ts, D>::type...>;
};
template <template <class> class S, class D0, class D>
  requires is_domain<D0>
struct rebind<S<D0>, D> {
  using type = S<D>;
};

// Structs templated on a configuration and the domain.
template <template <class, class> class S, class C, class D0, class D>
  requires is_domain<D0>
struct rebind<S<C, D0>, D> {
  using type = S<C, D>;
};

template <class T, class D>
using rebind_t = typename rebind<std::remove_cvref_t<T>, D>::type;

// Domain of a (possibly composite) type, found from its first leaf.
template <class T>
struct domain_of;
template <int W, bool S, class D>
struct domain_of<int_t<W, S, D>> {
  using type = D;
};
template <int W, int I, bool S, class D>
struct domain_of<fixed_t<W, I, S, D>> {
  using type = D;
};
template <class T, std::size_t N>
struct domain_of<std::array<T, N>> {
  using type = typename domain_of<T>::type;
};
template <class T, class... Ts>
struct domain_of<std::tuple<T, Ts...>> {
  using type = typename domain_of<T>::type;
};
template <template <class> class S, class D>
  requires(is_domain<D> && !detail::has_fields<S<D>>)
struct domain_of<S<D>> {
  using type = D;
};

namespace detail {
// The domain of a type, found from its first leaf.
template <class T>
struct domain_of_any {
  using type = typename domain_of<T>::type;
};
template <class T>
  requires is_number_v<T>
struct domain_of_any<T> {
  using type = typename number_base_t<T>::domain;
};
template <class T, std::size_t N>
struct domain_of_any<std::array<T, N>> {
  using type = typename domain_of_any<T>::type;
};
template <class T, class... Ts>
struct domain_of_any<std::tuple<T, Ts...>> {
  using type = typename domain_of_any<std::remove_cvref_t<T>>::type;
};
template <class T>
  requires(!is_number_v<T> && has_fields<T>)
struct domain_of_any<T> {
  using type = typename domain_of_any<
      std::remove_cvref_t<decltype(std::get<0>(std::declval<T&>().hls_fields()))>>::type;
};
}  // namespace detail

template <class T>
using domain_of_t = typename detail::domain_of_any<std::remove_cvref_t<T>>::type;

// Bits of every leaf of a value-domain object, in visiting order.
template <class T>
std::vector<u128> leaf_bits(const T& v) {
  std::vector<u128> out;
  auto copy = v;
  for_each_leaf_value(copy, [&](auto& leaf) { out.push_back(leaf.to_bits()); });
  return out;
}

}  // namespace hls
