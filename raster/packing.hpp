// Structs as 32-bit bank words, leaves packed in visiting order from bit 0 up: the
// command-list format that the host writes and the rasteriser reads (docs/banks.md).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "hls/hls.hpp"

namespace tailor::raster {

namespace detail {
template <class T>
struct packed_width;
template <int W, bool S, class D>
struct packed_width<hls::int_t<W, S, D>> {
  static constexpr int value = W;
};
template <int W, int I, bool S, class D>
struct packed_width<hls::fixed_t<W, I, S, D>> {  // its raw integer
  static constexpr int value = W;
};
template <class T, std::size_t N>
struct packed_width<std::array<T, N>> {
  static constexpr int value = static_cast<int>(N) * packed_width<T>::value;
};
template <class T>
  requires hls::detail::has_fields<T>
struct packed_width<T> {
  template <class Tuple>
  struct sum;
  template <class... Ts>
  struct sum<std::tuple<Ts...>> {
    static constexpr int value = (packed_width<std::remove_cvref_t<Ts>>::value + ... + 0);
  };
  static constexpr int value = sum<decltype(std::declval<T&>().hls_fields())>::value;
};
}  // namespace detail

template <class T>
inline constexpr int packed_bits = detail::packed_width<std::remove_cvref_t<T>>::value;
template <class T>
inline constexpr int packed_words = (packed_bits<T> + 31) / 32;

// Value domain: the words of a struct (host side).
template <class T>
std::vector<std::uint32_t> pack(const T& v) {
  std::vector<std::uint32_t> words(static_cast<std::size_t>(packed_words<T>), 0);
  int offset = 0;
  auto copy = v;
  hls::for_each_leaf_value(copy, [&](auto& leaf) {
    using N = std::remove_cvref_t<decltype(leaf)>;
    const hls::u128 bits = leaf.to_bits();
    for (int b = 0; b < N::width; ++b) {
      if ((bits >> b) & 1) words[static_cast<std::size_t>((offset + b) / 32)] |= 1u << ((offset + b) % 32);
    }
    offset += N::width;
  });
  return words;
}

namespace detail {
template <class T, class D, std::size_t N>
T unpack_leaves(const std::array<hls::uint<32, D>, N>& words) {
  static_assert(N >= static_cast<std::size_t>(packed_words<T>));
  T v;
  int offset = 0;
  hls::for_each_leaf_value(v, [&](auto& leaf) {
    using L = std::remove_cvref_t<decltype(leaf)>;
    static_assert(L::width <= 64, "unpack: leaves up to 64 bits");
    const int w = offset / 32, shift = offset % 32;
    const auto& w0 = words[static_cast<std::size_t>(w)];
    const auto& w1 = words[std::min<std::size_t>(N - 1, static_cast<std::size_t>(w + 1))];
    const auto& w2 = words[std::min<std::size_t>(N - 1, static_cast<std::size_t>(w + 2))];
    const auto window = hls::cat(w2, w1, w0) >> shift;
    leaf = hls::wrap<hls::rebind_t<L, hls::value_domain>>(window);
    offset += L::width;
  });
  return v;
}
}  // namespace detail

// Both domains: a struct from its words (leaves up to 64 bits wide).
template <class T, class D, std::size_t N>
T unpack(const std::array<hls::uint<32, D>, N>& words) {
  if constexpr (std::is_same_v<D, hls::value_domain>) {
    // The cycle model unpacks the item a consumer has not taken yet in every cycle that it
    // waits: the last words and their struct, per thread, are kept (a pure function's memo).
    thread_local struct {
      bool valid = false;
      std::array<hls::uint<32, D>, N> words{};
      T value{};
    } memo;
    if (!memo.valid || !hls::same_bits(memo.words, words)) {
      memo.value = detail::unpack_leaves<T>(words);
      memo.words = words;
      memo.valid = true;
    }
    return memo.value;
  } else {
    return detail::unpack_leaves<T>(words);
  }
}

}  // namespace tailor::raster
