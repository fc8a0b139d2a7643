// The colour fill's divide stage: a passed pixel in, u = s/q and v = t/q out with the pixel
// beside them, through the same pipelined perspective_divide() as the divider block.
#pragma once

#include <string>

#include "raster/colour_shade.hpp"

namespace tailor::raster {

template <class C>
inline constexpr int colour_words = C::width * C::height / C::pixel_format::pixels_per_word;

template <class C>
inline constexpr int colour_word_bits = hls::clog2(colour_words<C>);

// The pixels of one colour bank word, which the colour fill takes together (as the depth
// buffer's word holds as many depths): 2 (16-bit pixels) or 1 (32-bit).
template <class C>
inline constexpr int colour_group_pixels = C::pixel_format::pixels_per_word;

// A pixel that passed its depth test, on its way to the colour bank.
template <class C, class D>
struct colour_pixel_job {
  hls::uint<colour_word_bits<C>, D> word;
  hls::uint<1, D> half;  // the upper pixel of the word (0 where a word is one pixel)
  rgb8<D> colour;
  hls::uint<1, D> textured;
  HLS_FIELDS(word, half, colour, textured)
};

template <class C, class D>
struct undivided_pixel {
  colour_pixel_job<C, D> job;
  hls::sint<colour_divider::s_width, D> s, t;
  hls::uint<colour_divider::q_width, D> q;
  texture_descriptor<D> texture;
  HLS_FIELDS(job, s, t, q, texture)
};

template <class C, class D>
struct divided_pixel {
  colour_pixel_job<C, D> job;
  texel_coords<colour_divider::uv_width, D> uv;
  texture_descriptor<D> texture;
  HLS_FIELDS(job, uv, texture)
};

template <class C, class D>
struct colour_divide_unit : hls::block<D> {
  hls::stream_in<undivided_pixel<C, D>> in{this, "pixel"};
  hls::stream_out<divided_pixel<C, D>> out{this, "divided"};
  hls::out<hls::uint<1, D>> idle{this, "idle"};
  hls::pipeline<D> pipe{this, "divide", perspective_divider_stages};

  std::string module_name() const override { return std::string("colour_divide_") + C::name; }
  std::string source_header() const override { return "raster/colour_divide_unit.hpp"; }
  std::string purpose() const override { return "perspective divide of a passed pixel's s and t by q, the pixel carried beside"; }
  std::string timing() const override {
    return "latency " + std::to_string(perspective_divider_stages) + " cycles, a pixel a cycle; stalls when divided_ready is low";
  }

 protected:
  void behaviour() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) {
      divided_pixel<C, D> d;
      d.uv = perspective_divide<colour_divider>(divide_request(in.data.s, in.data.t, in.data.q, in.data.texture), [&] { p.stage(); });
      d.job = in.data.job;
      d.texture = in.data.texture;
      return d;
    });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
    idle = !pipe.occupied();
  }
};

}  // namespace tailor::raster
