// A signed multiplier built the way FPGA DSP blocks multiply: the wide operand split into
// signed 16-bit digits, each digit times the narrow operand in a 16x16 multiply whose
// inputs and product are registered, the digit products summed after.
//
//   hls::instance<hls::digit_multiplier<34, 16, D>> mul{this, "mul"};
//   mul->a = x;  mul->b = y;  mul.tick();  ...  auto p = mul->product;  // x * y of three cycles before
//
// Three register stages: the operands (so that the digits' carries start at a register),
// the digits, and the digit products. The last two are where a DSP block holds its
// registers (on iCE40 the SB_MAC16's input registers and its 16x16 product register; ECP5's
// MULT18X18D and Xilinx's DSP48E1 have the same two), so every path into and out of a DSP
// starts or ends at a register of the clock and static timing sees it whole. Digits are
// signed (a = sum of d_i 2^(16 i), each d_i in [-2^15, 2^15)): iCE40's DSP packs its
// registers only when both factors of a product have the same signedness, and the top
// digit is a sign extension, which packs too. The sum of the digit products is
// combinational: `product` is exact, and the register behind it is the caller's.
#pragma once

#include <array>
#include <string>

#include "hls/hls.hpp"

namespace hls {

template <int WA, int WB, class D>
struct digit_multiplier : block<D> {
  static constexpr int digit_bits = 16;
  static_assert(WB <= digit_bits, "hls::digit_multiplier: the narrow operand must fit one 16-bit digit");
  static_assert(WA >= 1 && WA + WB <= max_width, "hls::digit_multiplier: operand widths out of range");
  static constexpr int latency = 3;

  in<sint<WA, D>> a{this, "a"};
  in<sint<WB, D>> b{this, "b"};
  out<sint<WA + WB, D>> product{this, "product"};
  pipeline<D> multiply{this, "multiply", latency};

  std::string module_name() const override { return "digit_multiplier_" + std::to_string(WA) + "x" + std::to_string(WB); }
  std::string purpose() const override {
    return "signed multiplier: 16-bit digits of a times b in registered 16x16 products (DSP blocks), summed";
  }
  std::string source_header() const override { return "hls/digit_multiplier.hpp"; }
  std::string timing() const override {
    return "product is a * b of three cycles before (operands, digits, digit products registered); one product a cycle";
  }

 protected:
  void behaviour() override {
    using namespace hls::literals;
    const auto r = multiply.run(1_c, 1_c, [&](auto& p) {
      const sint<WA, D> wide = a;
      const sint<WB, D> factor = b;
      p.stage();
      const auto digits = digits_of(wide);
      p.stage();
      const auto products = products_of(digits, factor, std::make_index_sequence<digit_count>{});
      p.stage();
      return sum_of(products, std::make_index_sequence<digit_count>{});
    });
    product = r.data;
  }

 private:
  // Width of what is left of a after i digits: a digit's carry adds one value at the top.
  static constexpr int rest_width(int i) { return i == 0 ? WA : rest_width(i - 1) - (digit_bits - 1); }
  static constexpr int count_digits() {
    int n = 1;
    while (rest_width(n - 1) > digit_bits) ++n;
    return n;
  }
  static constexpr int digit_count = count_digits();

  // d_i = the low 16 bits of the rest, as signed; the rest moves on by 16 bits, plus one when
  // d_i took a borrow (its top bit set).
  template <int I = 0, int W, class... Done>
  static auto digits_of(const sint<W, D>& rest, const Done&... done) {
    if constexpr (I + 1 == digit_count) {
      return std::make_tuple(done..., hls::name(rest, "a_digit_" + std::to_string(I)));
    } else {
      const auto d = hls::name(as_signed(bits<digit_bits - 1, 0>(rest)), "a_digit_" + std::to_string(I));
      const auto next = wrap<sint<rest_width(I + 1), D>>((rest >> digit_bits) + bit<digit_bits - 1>(rest));
      return digits_of<I + 1>(next, done..., d);
    }
  }
  template <class Digits, std::size_t... I>
  static auto products_of(const Digits& digits, const sint<WB, D>& factor, std::index_sequence<I...>) {
    return std::make_tuple(hls::name(std::get<I>(digits) * factor, "digit_product_" + std::to_string(I))...);
  }
  template <class Products, std::size_t... I>
  static sint<WA + WB, D> sum_of(const Products& products, std::index_sequence<I...>) {
    using P = sint<WA + WB, D>;
    P sum{};
    ((sum = wrap<P>(sum + (P(std::get<I>(products)) << static_cast<int>(digit_bits * I)))), ...);
    return sum;
  }
};

}  // namespace hls
