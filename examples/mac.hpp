// A pipelined multiply-accumulate example that maps to one iCE40 SB_MAC16.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::examples {

using namespace hls::literals;

template <class D>
struct mac_operands {
  hls::sint<16, D> a, b;
  HLS_FIELDS(a, b)
};

// acc accumulates a*b of every valid operand pair, two cycles after it arrives;
// clear empties the accumulator (a product arriving in the same cycle is dropped).
template <class D>
struct mac : hls::block<D> {
  HLS_BLOCK_TYPES(D);

  hls::stream_in<mac_operands<D>> operands{this, "operands"};
  hls::in<bit> clear{this, "clear"};
  hls::out<sint<32>> acc{this, "acc"};

  hls::pipeline<D> multiply{this, "multiply", 1};
  hls::reg<sint<32>> sum{this, "sum", 0_c};

  std::string module_name() const override { return "mac16"; }
  std::string purpose() const override { return "16x16 signed multiply-accumulate into 32 bits (example)"; }
  std::string timing() const override {
    return "a product enters acc two cycles after its operands; one operand pair per cycle";
  }

 protected:
  void behaviour() override {
    auto product = multiply.run(operands.valid, 1_c, [&](auto& p) {
      auto full = hls::name(operands.data.a * operands.data.b, "product");
      p.stage();
      return full;
    });
    operands.ready = product.ready;
    hls::when(clear, [&] { sum.next = 0_c; }).elsewhen(product.valid, [&] {
      sum.next = hls::wrap<sint<32>>(sum + product.data);
    });
    acc = sum;
  }
};

}  // namespace tailor::examples
