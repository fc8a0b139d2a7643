// Every operator of the HLS types applied to two operands, written once as a generic
// function: the tests run it in the value domain, trace it, and co-simulate it as a block.
#pragma once

#include <string>
#include <tuple>

#include "hls/hls.hpp"

namespace tailor::test {

using namespace hls::literals;

template <class A, class B>
auto all_ops(const A& a, const B& b) {
  constexpr int W1 = A::width, W2 = B::width;
  constexpr bool S1 = A::is_signed, S2 = B::is_signed;
  using D = typename A::domain;
  // Results wider than 128 bits do not exist; those operators are left out.
  auto sums = [&] {
    if constexpr (hls::rules::plus_width(W1, S1, W2, S2) <= 128 && hls::rules::minus_width(W1, S1, W2, S2) <= 128)
      return std::tuple{a + b, a - b, -a, a + 1_c};
    else
      return std::tuple{};
  }();
  auto products = [&] {
    // A constant factor as well: unsigned 3 in a signed product needs 3 bits as a signed
    // operand, not the 2 the product's width leaves it (found by genfuzz: it printed as -1).
    if constexpr (W1 + W2 <= 128 && W1 + 2 <= 128) return std::tuple{a * b, a * 3_c};
    else return std::tuple{};
  }();
  auto logic = [&] {
    if constexpr (hls::rules::logic_width(W1, S1, W2, S2) <= 128)
      return std::tuple{a & b, a | b, a ^ b, hls::select(hls::bit<0>(b), a, b)};
    else
      return std::tuple{};
  }();
  auto compares = [&] {
    if constexpr (hls::rules::common_width(W1, S1, W2, S2) <= 128 || S1 == S2)
      return std::tuple{a == b, a != b, a < b, a <= b, a > b, a >= b};
    else
      return std::tuple{};
  }();
  auto shifts = [&] {
    if constexpr (!S2) return std::tuple{a << 3, a >> (W1 / 2), a << b, a >> b};
    else return std::tuple{a << 3, a >> (W1 / 2)};
  }();
  auto bitwise = std::tuple{~a, hls::bits<W1 - 1, W1 / 2>(a), hls::bit<0>(a), hls::and_reduce(a), hls::or_reduce(b),
                            hls::xor_reduce(a), hls::as_unsigned(a), a == 0_c,
                            // Prefix operators on prefix operators: printed in place, each needs its
                            // parentheses (||b does not lex, ^~a is the XNOR reduction; found by genfuzz).
                            hls::xor_reduce(~(a ^ b)), hls::or_reduce(hls::or_reduce(a & b))};
  auto concats = [&] {
    if constexpr (W1 + W2 <= 128) return std::tuple{hls::cat(a, b)};
    else return std::tuple{};
  }();
  // Quantisation and overflow, via a fixed-point reading of a's bits.
  constexpr int I = W1 / 2;  // at least as many fraction bits as the target below
  const auto f = hls::sfixed<W1, I, D>::from_raw_int(hls::as_signed(a));
  using target = hls::sfixed<(W1 > 4 ? W1 / 2 + 2 : 3), 2>;
  auto conversions = std::tuple{
      hls::resize<target, hls::quant::truncate, hls::overflow::wrap>(f).raw_int(),
      hls::resize<target, hls::quant::round_half_up, hls::overflow::saturate>(f).raw_int(),
      hls::resize<target, hls::quant::round_even, hls::overflow::saturate>(f).raw_int(),
      hls::saturate<hls::sint<5>>(a), hls::wrap<hls::uint<5>>(a)};
  return std::tuple_cat(sums, products, logic, compares, shifts, bitwise, concats, conversions);
}

template <int W1, bool S1, int W2, bool S2>
struct zoo_shape {
  template <class D>
  using type = decltype(all_ops(hls::int_t<W1, S1, D>{}, hls::int_t<W2, S2, D>{}));
};

// all_ops as a block: a combinational module with one output per operator, plus a register
// stage so that the block also has state.
template <int W1, bool S1, int W2, bool S2, class D>
struct op_zoo : hls::block<D> {
  using results = decltype(all_ops(hls::int_t<W1, S1, D>{}, hls::int_t<W2, S2, D>{}));
  hls::in<hls::int_t<W1, S1, D>> a{this, "a"};
  hls::in<hls::int_t<W2, S2, D>> b{this, "b"};
  hls::out<results> now{this, "now"};
  hls::out<results> late{this, "late"};
  hls::reg<results> held{this, "held"};

  std::string module_name() const override {
    return "op_zoo_" + std::string(S1 ? "s" : "u") + std::to_string(W1) + "_" + (S2 ? "s" : "u") + std::to_string(W2);
  }
 protected:
  void behaviour() override {
    const results r = all_ops(static_cast<const hls::int_t<W1, S1, D>&>(a), static_cast<const hls::int_t<W2, S2, D>&>(b));
    now = r;
    held.next = r;
    late = held;
  }
};

}  // namespace tailor::test
