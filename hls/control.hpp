// Control in both domains: select() for values, when() for conditional assignment.
//
// In the value domain when() is an if; in the traced domain both branches are traced under
// the condition stack, and an assignment to an object born outside a branch becomes a
// multiplexer (the last assignment wins, as in Chisel).
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

#include "hls/bits.hpp"

namespace hls {

// c ? a : b, with a result type that holds both exactly.
template <class DC, int W1, bool S1, class D1, int W2, bool S2, class D2>
constexpr auto select(const int_t<1, false, DC>& c, const int_t<W1, S1, D1>& a, const int_t<W2, S2, D2>& b) {
  constexpr int W = rules::logic_width(W1, S1, W2, S2);
  constexpr bool S = S1 || S2;
  if constexpr (detail::both_value<DC, detail::common_domain<D1, D2>>) {
    using R = int_t<W, S, value_domain>;
    return c ? R(a) : R(b);
  } else {
    auto& bld = net::builder::current();
    return int_t<W, S, traced_domain>::from_node(
        bld.mux(detail::node_of(c), detail::node_of(a), detail::node_of(b), W, S));
  }
}
template <class DC, int W, bool S, class D, long long V>
constexpr auto select(const int_t<1, false, DC>& c, const int_t<W, S, D>& a, constant<V> b) {
  return select(c, a, typename constant<V>::template as<D>(b));
}
template <class DC, int W, bool S, class D, long long V>
constexpr auto select(const int_t<1, false, DC>& c, constant<V> a, const int_t<W, S, D>& b) {
  return select(c, typename constant<V>::template as<D>(a), b);
}

namespace detail {
template <class D>
struct when_chain;

template <>
struct when_chain<value_domain> {
  bool taken;
  template <class F>
  when_chain& elsewhen(const int_t<1, false, value_domain>& c, F&& f) {
    if (!taken && c) {
      taken = true;
      std::forward<F>(f)();
    }
    return *this;
  }
  template <class F>
  void otherwise(F&& f) {
    if (!taken) std::forward<F>(f)();
  }
};

// Whether c tests one signal against a constant (state == IDLE): its subject and the value.
struct constant_test {
  std::uint32_t subject = net::none;
  u128 value = 0;
  static constant_test of(net::builder& b, std::uint32_t c) {
    const auto e = net::as_constant_equality(b.mod().nodes, c);
    return e.subject == net::none ? constant_test{} : constant_test{e.subject, b.at(e.constant).value};
  }
};

template <>
struct when_chain<traced_domain> {
  std::uint32_t any;  // OR of the conditions so far
  // While every condition so far tests one signal against distinct constants (the states of a
  // state machine), a test of it against another constant excludes them by itself: the branch
  // is guarded by that test alone, as a case statement would be, not by ~any & test.
  std::uint32_t subject = net::none;
  std::vector<u128> tested;

  static when_chain first(net::builder& b, std::uint32_t cond) {
    const auto t = constant_test::of(b, cond);
    when_chain chain{cond, t.subject, {}};
    if (t.subject != net::none) chain.tested.push_back(t.value);
    return chain;
  }

  template <class F>
  when_chain& elsewhen(const int_t<1, false, traced_domain>& c, F&& f) {
    auto& b = net::builder::current();
    const auto t = constant_test::of(b, c.node());
    const bool exclusive = subject != net::none && t.subject == subject &&
                           std::find(tested.begin(), tested.end(), t.value) == tested.end();
    const std::uint32_t guard = exclusive ? c.node() : b.logic_and(b.logic_not(any), c.node());
    if (exclusive) tested.push_back(t.value);
    else subject = net::none;
    b.push_condition(guard);
    std::forward<F>(f)();
    b.pop_condition();
    any = b.make(net::op::bit_or, 1, false, {any, c.node()});
    return *this;
  }
  template <class F>
  void otherwise(F&& f) {
    auto& b = net::builder::current();
    b.push_condition(b.logic_not(any));
    std::forward<F>(f)();
    b.pop_condition();
  }
};
}  // namespace detail

// when(c, then).elsewhen(c2, then2).otherwise(rest)
template <class D, class F>
detail::when_chain<D> when(const int_t<1, false, D>& c, F&& then) {
  if constexpr (std::is_same_v<D, value_domain>) {
    const bool taken = static_cast<bool>(c);
    if (taken) std::forward<F>(then)();
    return {taken};
  } else {
    auto& b = net::builder::current();
    const std::uint32_t cond = c.node();
    b.push_condition(cond);
    std::forward<F>(then)();
    b.pop_condition();
    return detail::when_chain<traced_domain>::first(b, cond);
  }
}

template <class D, class F, class G>
void when(const int_t<1, false, D>& c, F&& then, G&& otherwise) {
  when(c, std::forward<F>(then)).otherwise(std::forward<G>(otherwise));
}

}  // namespace hls
