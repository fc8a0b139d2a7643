// The pixel packer as a block: N interpolated colours and their coverage in, bank writes out.
#pragma once

#include <array>
#include <string>

#include "raster/bank_request.hpp"
#include "raster/pixel_packer.hpp"

namespace tailor::raster {

// A packer's shape: N pixels of format F a group, their colour channels sint<W> with Frac
// fraction bits.
template <class F, int N, int W, int Frac>
struct packer_shape {
  static_assert(W > Frac && Frac >= 0, "pixel_packer: the colour needs integer bits above its fraction bits");
  using format = F;
  static constexpr int pixels = N;
  static constexpr int colour_bits = W;
  static constexpr int frac_bits = Frac;
};

// N pixels' interpolated channels (sint<W>, Frac fraction bits, channel units) and their
// coverage, for address `word` of the banks (word k of the group goes to bank request k, as
// the fill writes a group across banks).
template <class S, class D>
struct colour_group {
  hls::uint<19, D> word;
  std::array<std::array<hls::sint<S::colour_bits, D>, S::format::channels>, S::pixels> colour;
  std::array<hls::uint<1, D>, S::pixels> covered;
  HLS_FIELDS(word, colour, covered)
};

template <class S, class D>
struct pixel_packer : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using F = typename S::format;
  static constexpr int N = S::pixels, W = S::colour_bits, Frac = S::frac_bits;
  static constexpr int words = packed_pixels<F, N, D>::words;
  using writes = std::array<bank_request<D>, words>;

  hls::stream_in<colour_group<S, D>> in{this, "in"};
  hls::stream_out<writes> out{this, "out"};
  hls::pipeline<D> stages{this, "pack", 1};

  // The geometric-visualisation shape (two pixels, S7.16 colour) is the plain name, as shipped.
  std::string module_name() const override {
    const bool gv_shape = N == 2 && W == 24 && Frac == 16;
    return "pixel_packer_" + F::name() +
           (gv_shape ? "" : "_n" + std::to_string(N) + "_w" + std::to_string(W) + "_f" + std::to_string(Frac));
  }
  std::string source_header() const override { return "raster/pixel_packer_unit.hpp"; }
  std::string purpose() const override {
    return std::to_string(N) + " " + F::name() + " pixels from interpolated colour (rounded, saturated) to " +
           std::to_string(words) + " bank word(s) with byte enables";
  }
  std::string timing() const override { return "latency 1 cycle, a group a cycle; stalls when out_ready is low"; }

 protected:
  void behaviour() override {
    auto result = stages.run(in.valid, out.ready, [&](auto& p) {
      std::array<pixel<F, D>, N> px;
      for (int i = 0; i < N; ++i) {
        const hls::scope s{"pixel", i};
        auto fields = px[static_cast<std::size_t>(i)].hls_fields();
        [&]<std::size_t... C>(std::index_sequence<C...>) {
          const auto& colour = in.data.colour[static_cast<std::size_t>(i)];
          ((std::get<C>(fields) = hls::name(channel_from_fixed<F::channel_bits[C], Frac>(colour[C]), "channel_", C)), ...);
        }(std::make_index_sequence<F::channels>{});
      }
      const auto packed = pack<F, N>(px, in.data.covered);
      writes w;
      for (int k = 0; k < words; ++k) {
        const auto ks = static_cast<std::size_t>(k);
        const hls::scope s{"word", k};
        w[ks].addr = in.data.word;
        w[ks].wdata = hls::name(packed.word[ks], "data");
        w[ks].byte_enable = hls::name(packed.byte_enable[ks], "byte_enable");
        w[ks].write = hls::name(hls::or_reduce(packed.byte_enable[ks]), "write");
        w[ks].read = 0_c;
      }
      p.stage();
      return w;
    });
    out.valid = result.valid;
    out.data = result.data;
    in.ready = result.ready;
  }
};

}  // namespace tailor::raster
