// A datapath schedule for serial units: runs a datapath function through one shared
// multiplier, one operation a step, so a unit too small for the function's multipliers and
// too slow for its longest paths still computes it exactly (the serial fill,
// serial_fill_unit.hpp).
//
// A function makes two kinds of operations through its `mul` argument: products, mul(x, y),
// and kept values, mul.keep(x), where a serial unit may register a value to cut a long path
// (the natural schedule, natural_product, multiplies and keeps nothing). Called as step k,
// the function's k-th operation either hands its operands to the shared multiplier or writes
// its value into register k; earlier operations read their registers, and later ones read 0,
// which is harmless because an operation depends only on the operations before it (the
// function is straight-line code with each operation in a statement of its own). Called as
// step N, with every operation registered, the function computes its result. The function is
// the one the C-sim calls with the natural product, so the results agree bit for bit.
//
// The shared multiplier is A x B bits, signed, with B the narrow side (one DSP digit,
// hls/digit_multiplier.hpp): a product whose factors both are wider than B is made of three
// operations, x times the low B - 1 bits of y, x times the rest, and their exact sum kept.
// Fixed-point factors and values pass as their raw integers (a product's fraction bits are
// its factors' together), so registers and the multiplier hold bits whatever their format.
#pragma once

#include <array>
#include <stdexcept>
#include <vector>

#include "hls/hls.hpp"

namespace tailor::raster {

template <int A, int B, int W, std::size_t N, class D>
class products_in_turn {
 public:
  using operand_a = hls::sint<A, D>;
  using operand_b = hls::sint<B, D>;
  using word = hls::sint<W, D>;  // a product or a kept value
  enum class operation { product, kept };
  static constexpr int capacity = static_cast<int>(N);
  static_assert(A + B <= W, "products_in_turn: a register word must hold a product");

  // `registers`: the operations' registers; `next`: their next values (kept values go there).
  products_in_turn(int step, const std::array<word, N>& registers, std::array<word, N>& next, operand_a& a, operand_b& b)
      : step_(step), registers_(&registers), next_(&next), a_(&a), b_(&b) {}

  template <class X, class Y>
  auto operator()(const X& x, const Y& y) {
    using P = decltype(x * y);
    if constexpr (fits_b<Y>) {
      return issue<P>(x, y);
    } else if constexpr (fits_b<X>) {
      return issue<P>(y, x);  // the narrow factor on the narrow side
    } else {
      constexpr int L = B - 1;  // y = high 2^L + low, low unsigned (a signed B-bit operand)
      const auto xr = hls::raw(x), yr = hls::raw(y);
      using Pr = decltype(xr * yr);
      const auto low = hls::bits<L - 1, 0>(yr);
      const auto high_bits = hls::bits<Y::width - 1, L>(yr);
      const auto high = [&] {
        if constexpr (Y::is_signed) return hls::as_signed(high_bits);
        else return high_bits;
      }();
      static_assert(fits_b<std::remove_cvref_t<decltype(high)>>, "products_in_turn: a factor is too wide for two passes");
      const auto from_low = issue<decltype(xr * low)>(xr, low);
      const auto from_high = issue<decltype(xr * high)>(xr, high);
      // Their sum is a kept value: the add stays off the paths that read the product.
      return hls::from_raw<P>(keep(hls::wrap<hls::rebind_t<Pr, hls::value_domain>>((Pr(from_high) << L) + from_low)));
    }
  }

  template <class X>
  X keep(const X& x) {
    const int i = begin(operation::kept);
    X r{};
    if (i == step_) (*next_)[static_cast<std::size_t>(i)] = word(hls::raw(x));  // must fit a register word
    if (i < step_) r = hls::from_raw<X>((*registers_)[static_cast<std::size_t>(i)]);
    return r;
  }

  int calls() const { return static_cast<int>(operations_.size()); }
  const std::vector<operation>& operations() const { return operations_; }

 private:
  // A factor fits the narrow side: a signed B-bit operand.
  template <class T>
  static constexpr bool fits_b = T::is_signed ? T::width <= B : T::width <= B - 1;

  // One pass through the multiplier: u on the wide side, v on the narrow one.
  template <class P, class U, class V>
  P issue(const U& u, const V& v) {
    const int i = begin(operation::product);
    P r{};
    // The operands must fit the shared multiplier (a compile-time error otherwise).
    if (i == step_) {
      *a_ = operand_a(hls::raw(u));
      *b_ = operand_b(hls::raw(v));
    }
    if (i < step_) r = hls::from_raw<P>((*registers_)[static_cast<std::size_t>(i)]);
    return r;
  }

  int begin(operation op) {
    const int i = calls();
    if (i >= capacity) throw std::logic_error("products_in_turn: the function makes more operations than there are registers");
    operations_.push_back(op);
    return i;
  }

  int step_;
  const std::array<word, N>* registers_;
  std::array<word, N>* next_;
  operand_a* a_;
  operand_b* b_;
  std::vector<operation> operations_;
};

}  // namespace tailor::raster
