// Assigns only the leaves of a composite that differ from a reference, for state machines
// that update a large register one small part at a time.
//
//   when(step == k, [&] { auto next = state; update(next); hls::assign_changed(state.next, next, state); });
//
// In the value domain it is a plain assignment. In the traced domain a leaf whose source is
// the reference's own node is left alone, so a big register gets a multiplexer only where a
// step writes it. This is exact only when at most one of the guarding conditions holds in
// a cycle (as with one-step-per-cycle state machines): then skipping "assign the old value"
// changes nothing.
#pragma once

#include <vector>

#include "hls/block.hpp"

namespace hls {

template <class T>
void assign_changed(T& dst, const T& src, const T& reference) {
  if constexpr (std::is_same_v<domain_of_t<T>, value_domain>) {
    dst = src;
  } else {
    auto d = leaves_of(dst);
    auto s_copy = src;
    auto r_copy = reference;
    auto s = leaves_of(s_copy);
    auto r = leaves_of(r_copy);
    std::vector<bool> changed(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) changed[i] = s[i].access->node() != r[i].access->node();
    std::size_t i = 0;
    for_each_leaf_value(dst, [&](auto& leaf) {
      using N = std::remove_cvref_t<decltype(leaf)>;
      if (changed[i]) leaf = N::from_node(s[i].access->node());
      ++i;
    });
  }
}

}  // namespace hls
