// Source names for traced values, and name scopes; both are no-ops in the value domain.
//
//   auto sum = hls::name(a + b, "sum");     // emitted as `wire ... sum = ...`
//   hls::name(step, "offset_", pixels);     // parts (strings, integers, states) joined: offset_3
//   hls::name_fields(state);                // each field by its own name: tx, m_0
//   hls::scope s{"lane", l};                // names inside read lane3_<name>
//
// A name given in parts is put together only while tracing, so that a datapath function the
// C-sim calls per pixel pays nothing for its names.
#pragma once

#include <concepts>
#include <string>
#include <string_view>

#include "hls/builder.hpp"
#include "hls/leaves.hpp"
#include "hls/state_enum.hpp"

namespace hls {

namespace detail {
inline void append_name_part(std::string& s, std::string_view part) { s += part; }
template <std::integral I>
void append_name_part(std::string& s, I part) {
  s += std::to_string(part);
}
template <state_enum E>
void append_name_part(std::string& s, E part) {
  s += state_name(part);
}
template <class... Parts>
std::string join_name(const Parts&... parts) {
  std::string s;
  (append_name_part(s, parts), ...);
  return s;
}
}  // namespace detail

template <class T, class... Parts>
T name(T x, const Parts&... parts) {
  static_assert(sizeof...(Parts) > 0, "hls::name: give the name");
  if constexpr (std::is_same_v<domain_of_t<T>, traced_domain>) {
    const std::string n = detail::join_name(parts...);
    auto& b = net::builder::current();
    for_each_leaf(x, [&](auto& leaf, const std::string& suffix, const std::string&) {
      b.set_name(leaf.node(), n + suffix);
    });
  }
  return x;
}

// Names every leaf of a struct, array or tuple by its field path alone: a setup_state's
// fields become tx, m_0, in_v0_x (with the scope's prefix), as its HLS_FIELDS say.
template <class T>
T name_fields(T x) {
  if constexpr (std::is_same_v<domain_of_t<T>, traced_domain>) {
    auto& b = net::builder::current();
    for_each_leaf(x, [&](auto& leaf, const std::string& suffix, const std::string&) {
      if (suffix.size() > 1) b.set_name(leaf.node(), suffix.substr(1));
    });
  }
  return x;
}

class scope {
 public:
  template <class... Parts>
  explicit scope(const Parts&... parts) : b_(net::builder::active()) {
    static_assert(sizeof...(Parts) > 0, "hls::scope: give the name");
    if (b_) [[unlikely]] push(*b_, parts...);
  }
  ~scope() {
    if (b_) [[unlikely]] pop(*b_);
  }
  scope(const scope&) = delete;
  scope& operator=(const scope&) = delete;

 private:
  // Out of line: outside tracing (a C-sim calling a datapath function per pixel) a scope is
  // then a load and a test, and the loop around it stays small enough to unroll.
  template <class... Parts>
  [[gnu::cold, gnu::noinline]] static void push(net::builder& b, const Parts&... parts) {
    b.push_scope(detail::join_name(parts...));
  }
  [[gnu::cold, gnu::noinline]] static void pop(net::builder& b) { b.pop_scope(); }

  net::builder* b_;
};

}  // namespace hls
