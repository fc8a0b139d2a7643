// A shading unit as a block of its own: counts in, the frame's pixels out, through its stages (its Verilog, and its co-simulation alone).
#pragma once

#include <string>

#include "hls/hls.hpp"
#include "raster/shading_unit.hpp"

namespace tailor::raster {

template <shading_unit S, class D>
struct shading_unit_block : hls::block<D> {
  using F = typename S::format;
  hls::stream_in<hls::uint<S::count_bits, D>> counts{this, "counts"};
  hls::stream_out<pixel<F, D>> out{this, "pixel"};
  hls::pipeline<D> stages{this, "shading", S::stages};

  std::string module_name() const override { return S::name(); }
  std::string purpose() const override {
    return "shading unit: " + std::to_string(S::count_bits) + "-bit counts to " + F::name() + " pixels";
  }
  std::string timing() const override {
    return "a pixel a cycle, " + std::to_string(S::stages) + (S::stages == 1 ? " cycle's latency" : " cycles' latency");
  }

 protected:
  void behaviour() override {
    const auto r = stages.run(counts.valid, out.ready, [&](auto& p) {
      return S::pixel_of(static_cast<const hls::uint<S::count_bits, D>&>(counts.data), [&] { p.stage(); });
    });
    out.valid = r.valid;
    out.data = r.data;
    counts.ready = r.ready;
  }
};

// The block as a template of the domain alone, for hls::trace and the co-simulation harness.
template <shading_unit S>
struct shading_unit_of {
  template <class D>
  using block = shading_unit_block<S, D>;
};

}  // namespace tailor::raster
