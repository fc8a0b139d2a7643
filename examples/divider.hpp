// A restoring divider example, unrolled and cut into N pipeline stages: one result a cycle.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::examples {

using namespace hls::literals;

template <int W, class D>
struct division_operands {
  hls::uint<W, D> dividend, divisor;
  HLS_FIELDS(dividend, divisor)
};

template <int W, class D>
struct division_result {
  hls::uint<W, D> quotient, remainder;
  HLS_FIELDS(quotient, remainder)
};

// Unsigned W-bit division. Dividing by zero gives an all-ones quotient and the dividend
// as remainder (what the restoring recurrence computes), in every view.
template <int W, int N, class D>
struct divider : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  static_assert(N >= 1 && N <= W, "divider: the stage count N must be in 1..W");

  hls::stream_in<division_operands<W, D>> in{this, "in"};
  hls::stream_out<division_result<W, D>> out{this, "out"};
  hls::pipeline<D> stages{this, "divide", N};

  std::string module_name() const override { return "divider_w" + std::to_string(W) + "_n" + std::to_string(N); }
  std::string purpose() const override { return "restoring unsigned divider, pipelined (example)"; }
  std::string timing() const override {
    return "latency " + std::to_string(N) + " cycles, one division per cycle; stalls when out_ready is low";
  }

 protected:
  void behaviour() override {
    auto result = stages.run(in.valid, out.ready, [&](auto& p) {
      uint<W> remainder = 0_c;
      uint<W> quotient = 0_c;
      for (int k = 1; k <= W; ++k) {
        const int i = W - k;  // dividend bit brought down in this step
        const auto shifted = hls::cat(remainder, in.data.dividend[i]);
        const auto difference = shifted - in.data.divisor;
        const bit fits = difference >= 0_c;
        remainder = hls::name(hls::wrap<uint<W>>(hls::select(fits, difference, shifted)), "rem_" + std::to_string(i));
        quotient = hls::name(hls::wrap<uint<W>>(hls::cat(quotient, fits)), "quo_" + std::to_string(i));
        // Stage cuts spread the W steps evenly over the N stages; the last cut registers the result.
        if ((k * N) / W > ((k - 1) * N) / W) p.stage();
      }
      return division_result<W, D>{quotient, remainder};
    });
    out.valid = result.valid;
    out.data = result.data;
    in.ready = result.ready;
  }
};

}  // namespace tailor::examples
