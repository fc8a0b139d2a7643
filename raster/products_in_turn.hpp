// A multiplier functor that runs a datapath function through one shared multiplier, one
// product a step, so a unit too small for the function's multipliers still computes it
// exactly (the serial fill, serial_fill_unit.hpp).
//
// Called as step k, the function's k-th product hands its operands to the shared
// multiplier and the earlier products come from their registers; the later ones read 0,
// which is harmless because a product's operands only depend on the products before it
// (the function is straight-line code with each product in a statement of its own). Called
// as step N, with every product registered, the function computes its result. The function
// is the same one the C-sim calls with the natural product, so the results agree bit for bit.
#pragma once

#include <array>
#include <stdexcept>

#include "hls/hls.hpp"

namespace tailor::raster {

template <int A, int B, std::size_t N, class D>
class products_in_turn {
 public:
  using operand_a = hls::sint<A, D>;
  using operand_b = hls::sint<B, D>;
  using product = hls::sint<A + B, D>;
  static constexpr int capacity = static_cast<int>(N);

  products_in_turn(int step, const std::array<product, N>& products, operand_a& a, operand_b& b)
      : step_(step), products_(&products), a_(&a), b_(&b) {}

  template <class X, class Y>
  auto operator()(const X& x, const Y& y) {
    using P = decltype(x * y);
    const int i = calls_++;
    if (i >= capacity) throw std::logic_error("products_in_turn: the function makes more products than there are registers");
    P r{};
    // The operands must fit the shared multiplier (a compile-time error otherwise).
    if (i == step_) {
      *a_ = operand_a(x);
      *b_ = operand_b(y);
    }
    if (i < step_) r = hls::wrap<hls::rebind_t<P, hls::value_domain>>((*products_)[static_cast<std::size_t>(i)]);
    return r;
  }

  int calls() const { return calls_; }

 private:
  int step_;
  const std::array<product, N>* products_;
  operand_a* a_;
  operand_b* b_;
  int calls_ = 0;
};

}  // namespace tailor::raster
