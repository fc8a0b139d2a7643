// The shading unit a configuration names: what maps a pixel's sensor counts to a pixel of the frame's format.
//
// A shading unit is a type with
//   using format = <a pixel format>;           the frame's pixels it makes (raster/pixel_format.hpp)
//   static constexpr int count_bits = N;       the counts it takes (the infrared model's width)
//   static constexpr int stages = K;           its latency: the pipeline stages it adds to the fill
//   static std::string name();                 its module's name in the Verilog
//   template <class D, class Stage>
//   static pixel<format, D> pixel_of(const hls::uint<count_bits, D>& counts, Stage&& stage);
// pixel_of() is a pure datapath function written once for both domains: the C-sim calls it
// with a stage() that does nothing, the fill's shading pipeline with one that registers its
// values there (one lane of the fill each), so it calls stage() exactly `stages` times.
// docs/raster.md, "Writing a shading unit of your own".
#pragma once

#include <concepts>
#include <cstdint>
#include <string>

#include "raster/pixel_packer.hpp"

namespace tailor::raster {

namespace detail {
struct no_stage {
  void operator()() const {}
};
}  // namespace detail

template <class S>
concept shading_unit = requires(const hls::uint<S::count_bits, hls::value_domain>& counts) {
  typename S::format;
  requires S::count_bits >= 1;
  requires S::stages >= 0;
  { S::name() } -> std::convertible_to<std::string>;
  { S::pixel_of(counts, detail::no_stage{}) } -> std::same_as<pixel<typename S::format, hls::value_domain>>;
};

// The built-in unit: the counts are the frame's grey pixels, as they are (no logic, no stage).
template <int N>
struct grey_counts {
  using format = grey_format<N>;
  static constexpr int count_bits = N;
  static constexpr int stages = 0;
  static std::string name() { return "grey_counts"; }
  template <class D, class Stage>
  static pixel<format, D> pixel_of(const hls::uint<N, D>& counts, Stage&&) {
    pixel<format, D> p;
    p.grey = counts;
    return p;
  }
};

template <class S>
inline constexpr bool is_grey_counts = false;
template <int N>
inline constexpr bool is_grey_counts<grey_counts<N>> = true;

// A pixel as the bits of its slot in a bank word (what a frame of the C-sim holds).
template <class F>
std::uint32_t slot_bits(const pixel<F, hls::value_domain>& p) {
  word_pixels<F, hls::value_domain> word{};
  word[0] = p;
  const auto all = pack_word<F>(word).to_uint64();
  return static_cast<std::uint32_t>(F::slot_bits == 32 ? all : all & ((std::uint64_t{1} << F::slot_bits) - 1));
}

// The C-sim's view of a unit: counts to the frame pixel's slot bits.
template <shading_unit S>
std::uint32_t shaded_slot(const hls::uint<S::count_bits, hls::value_domain>& counts) {
  return slot_bits<typename S::format>(S::pixel_of(counts, detail::no_stage{}));
}

}  // namespace tailor::raster
