// arr[i] for an index known only at run time: a balanced tree of multiplexers on the index's
// bits (log2 N levels, not a chain of N), in both domains; an index past the end reads arr[0].
//
//   const bit line_active = hls::element(actives, line);
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "hls/control.hpp"
#include "hls/operators.hpp"

namespace hls {

template <class T, std::size_t N, int W, class D>
T element(const std::array<T, N>& arr, const int_t<W, false, D>& i) {
  static_assert(N > 0);
  if constexpr (std::is_same_v<D, value_domain>) {
    const auto k = static_cast<std::size_t>(i.to_uint64());
    return k < N ? arr[k] : arr[0];
  } else {
    // Level b halves the candidates on bit b of the index; a missing partner is arr[0].
    std::vector<T> level(arr.begin(), arr.end());
    for (int b = 0; level.size() > 1 && b < W; ++b) {
      std::vector<T> next;
      for (std::size_t j = 0; j < level.size(); j += 2) {
        T chosen = level[j];
        const T& other = j + 1 < level.size() ? level[j + 1] : arr[0];
        when(i[b], [&] { chosen = other; });
        next.push_back(chosen);
      }
      level = std::move(next);
    }
    T result = level[0];
    // Index bits above the tree's: an index that has any of them is past the end.
    constexpr int tree_bits = [] {
      int bits = 0;
      while ((std::size_t{1} << bits) < N) ++bits;
      return bits;
    }();
    if constexpr (W > tree_bits) when(i >= int_t<W, false, D>(N), [&] { result = arr[0]; });
    return result;
  }
}

}  // namespace hls
