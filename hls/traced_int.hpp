// The traced domain's integer: a handle to a netlist node, with when()-aware assignment.
#pragma once

#include <concepts>
#include <string>

#include "hls/builder.hpp"
#include "hls/state_enum.hpp"
#include "hls/value_int.hpp"

namespace hls {

template <int W, bool S>
class int_t<W, S, traced_domain> {
  static_assert(checked_width<W>::value == W);

 public:
  using domain = traced_domain;
  static constexpr int width = W;
  static constexpr bool is_signed = S;

  // Default: the constant zero, made in whichever module first uses it, so that block
  // members can be built before tracing starts.
  int_t() : depth_(net::builder::active_depth()) {}
  int_t(const int_t& other) : node_(other.node_), owner_(other.owner_), depth_(net::builder::active_depth()) {}

  // Assignment inside when() keeps the old value when the branch is not taken, exactly as
  // a plain assignment in the value domain that only runs when the branch is taken.
  int_t& operator=(const int_t& other) {
    assign(other.node());
    return *this;
  }

  template <int W2, bool S2>
    requires(rules::lossless(W2, S2, W, S))
  int_t(const int_t<W2, S2, traced_domain>& other) : depth_(net::builder::active_depth()) {
    set(net::builder::current().resize(other.node(), W, S));
  }
  template <int W2, bool S2>
    requires(rules::lossless(W2, S2, W, S))
  int_t(const int_t<W2, S2, value_domain>& other) : depth_(net::builder::active_depth()) {
    set(net::builder::current().constant(W, S, other.to_bits()));
  }
  // Deleted (see value_int.hpp): the traits tell the truth, the rule shows where declared.
  template <int W2, bool S2, class D2>
    requires(!rules::lossless(W2, S2, W, S))
  explicit int_t(const int_t<W2, S2, D2>&) = delete;  // hls: implicit conversion could lose a value (narrower, or signed to unsigned): write hls::wrap<T>(x), hls::saturate<T>(x) or hls::resize<T, quantisation, overflow>(x)
  template <int W2, bool S2, class D2>
    requires(!rules::lossless(W2, S2, W, S))
  int_t& operator=(const int_t<W2, S2, D2>&) = delete;  // hls: implicit conversion could lose a value (narrower, or signed to unsigned): write hls::wrap<T>(x), hls::saturate<T>(x) or hls::resize<T, quantisation, overflow>(x)
  template <long long V>
  int_t(constant<V>) : depth_(net::builder::active_depth()) {
    static_assert(detail::fits<W, S>(V), "hls: the constant does not fit this integer type");
    if constexpr (V != 0) set(net::builder::current().constant(W, S, static_cast<u128>(V)));
  }
  // A state of a state machine: a constant named after its enumerator (a localparam).
  template <state_enum E>
  int_t(E e) : depth_(net::builder::active_depth()) {
    static_assert(holds_states<W, S, E>(), "hls: this integer type cannot hold every state of the enum");
    set(net::builder::current().named_constant(W, S, static_cast<u128>(static_cast<int>(e)), state_name(e)));
  }
  // A native integer at generation time is a constant (a template parameter, a loop index).
  template <std::integral T>
  explicit int_t(T x) : depth_(net::builder::active_depth()) {
    const auto v = int_t<W, S, value_domain>(x);  // same range check as the value domain
    set(net::builder::current().constant(W, S, v.to_bits()));
  }

  static int_t from_node(std::uint32_t id) {
    int_t r;
    r.set(id);
    return r;
  }

  // The node, made now if this is the lazy zero.
  std::uint32_t node() const {
    net::builder& b = net::builder::current();
    if (node_ == net::none) return b.constant(W, S, 0);
    if (owner_ != b.serial()) {
      throw net::trace_error("hls: a traced value from module of another builder used in '" + b.mod().name +
                             "' (read a child's ports, not its internals)");
    }
    return node_;
  }
  bool is_lazy_zero() const { return node_ == net::none; }

  // Replaces the handle without the when() rule: used by ports and registers when binding.
  void set(std::uint32_t id) {
    node_ = id;
    owner_ = net::builder::current().serial();
  }
  void reset_to_zero() { node_ = net::none; }
  void rebirth() { depth_ = net::builder::active_depth(); }

  template <class B>
    requires std::same_as<B, bool>
  explicit operator B() const {
    static_assert(always_false<B>,
                  "hls: a traced value cannot be a C++ condition (if, ?:, while, &&): "
                  "write hls::select(c, a, b) for values or hls::when(c, then, otherwise) for assignments");
    return false;
  }

  template <int Hi, int Lo>
  int_t<Hi - Lo + 1, false, traced_domain> bits() const {
    static_assert(0 <= Lo && Lo <= Hi && Hi < W, "hls: slice bounds out of range");
    return int_t<Hi - Lo + 1, false, traced_domain>::from_node(
        net::builder::current().make(net::op::slice, Hi - Lo + 1, false, {node()}, Lo));
  }
  template <int I>
  int_t<1, false, traced_domain> bit() const {
    return bits<I, I>();
  }
  // A constant index known at generation time.
  int_t<1, false, traced_domain> operator[](int i) const {
    if (i < 0 || i >= W) throw net::trace_error("hls: bit index out of range");
    return int_t<1, false, traced_domain>::from_node(
        net::builder::current().make(net::op::slice, 1, false, {node()}, i));
  }

  static int_t min() { return int_t(int_t<W, S, value_domain>::min()); }
  static int_t max() { return int_t(int_t<W, S, value_domain>::max()); }

 private:
  void assign(std::uint32_t v) {
    net::builder& b = net::builder::current();
    if (b.in_pipeline() && depth_ < b.pipeline_barrier()) {
      throw net::trace_error("hls: a pipeline body assigned a value born outside it (block state or an outer "
                             "variable); a body must be a pure function that returns its result");
    }
    if (b.depth() > depth_) {
      const std::uint32_t old = node();
      set(b.mux(b.condition_since(depth_), v, old, W, S));
    } else {
      set(v);
    }
  }

  std::uint32_t node_ = net::none;
  int owner_ = 0;
  int depth_ = 0;
};

template <int W, bool S>
using traced_int = int_t<W, S, traced_domain>;

}  // namespace hls
