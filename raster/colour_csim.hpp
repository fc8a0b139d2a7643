// The untimed C-sim of a Gouraud, depth-buffered, perspective-textured configuration (gv):
// setup, the span walk, and per pixel the planes, the depth test, the perspective divide, the
// texture sample, MODULATE and the pixel packer, each the datapath function its block runs.
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "raster/colour_divide_unit.hpp"
#include "raster/depth_csim.hpp"
#include "raster/setup.hpp"
#include "raster/spans.hpp"
#include "raster/texel_filter.hpp"

namespace tailor::raster {

// A frame for a colour configuration: triangles in draw order, the texture bank's words
// (from word 0), the background pixel, and the depth test the frame's triangles take (a
// control register of the hardware, so one for the whole frame).
template <class C>
struct colour_frame_job {
  std::vector<input_triangle<C, hls::value_domain>> triangles;
  std::vector<std::uint32_t> texture_words;
  std::array<int, 3> background{0, 0, 0};  // 8-bit red, green, blue
  depth_func depth_function = depth_func::less;
  bool depth_write = true;
  // A later batch of a frame: drawn over the frame's colour as it is (no clear to the
  // background), and/or over its depth buffer as it is (no new depth frame).
  bool keep_colour = false, keep_depth = false;
};

struct colour_counts {
  long long triangles = 0, valid_triangles = 0, spans = 0;
  long long fragments = 0;  // pixel centres covered
  long long passed = 0;     // fragments that passed the depth test (and were written)
  long long textured = 0;   // of those, textured
};

namespace detail {
[[noreturn, gnu::cold, gnu::noinline]] inline void csim_while_tracing() {
  throw std::logic_error("colour_csim: the untimed C-sim runs outside tracing (a builder is active)");
}
}  // namespace detail

template <class C>
class colour_csim {
  static_assert(C::spec.shading == shading_model::gouraud && C::spec.hidden == hidden_surface::depth_buffer,
                "colour_csim: Gouraud colour and a depth buffer");

 public:
  using V = hls::value_domain;
  using P = typename C::pixel_format;
  static constexpr int F = formats<C>::F;
  static constexpr int words = C::width * C::height / P::pixels_per_word;

  colour_csim() : depth_(words) {}

  // Renders a frame into the colour bank's words (word (y * width + x) / P, pixel x % P in
  // slot x % P of that word, P the pixels a word). The depth buffer starts the frame by its next tag.
  colour_counts render(const colour_frame_job<C>& job, std::vector<std::uint32_t>& frame) {
    if (!job.keep_colour) clear_colour(job.background, frame);
    if (!job.keep_depth) clear_depth();
    return draw(job, frame);
  }

  // The parts of a frame, for a host that draws a frame in several jobs (an OpenGL driver
  // whose state changes within a frame): every word the background; the depth buffer cleared
  // (its next tag); the job's triangles drawn over the frame as it is, with the job's depth test.
  static void clear_colour(const std::array<int, 3>& background_rgb, std::vector<std::uint32_t>& frame) {
    frame.assign(words, background_word(background_rgb));
  }
  // The bank word of every pixel the background (8-bit red, green, blue): the colour clear's,
  // and the colour top's control_background.
  static std::uint32_t background_word(const std::array<int, 3>& background_rgb) {
    const auto background = colour_pixel<C>(rgb8<V>{hls::uint<8, V>(background_rgb[0]), hls::uint<8, V>(background_rgb[1]),
                                                    hls::uint<8, V>(background_rgb[2])});
    word_pixels<P, V> slots;
    slots.fill(background);
    return static_cast<std::uint32_t>(pack_word<P>(slots).to_uint64());
  }
  void clear_depth() { depth_.new_frame(); }
  // The depth (1 - q, the configuration's depth bits) the depth buffer holds for pixel (x, y) in this frame.
  std::uint32_t depth_at(int x, int y) const {
    const auto d = depth_.read(static_cast<std::size_t>(y * C::width + x) / per_word, (1u << depth_format::bits) - 1);
    return static_cast<std::uint32_t>(d[static_cast<std::size_t>(x % per_word)].to_uint64());
  }

  colour_counts draw(const colour_frame_job<C>& job, std::vector<std::uint32_t>& frame) {
    if (frame.size() != static_cast<std::size_t>(words)) {
      throw std::invalid_argument("colour_csim::draw: the frame has " + std::to_string(frame.size()) + " words, not " +
                                  std::to_string(words));
    }
    colour_counts n;
    for (const auto& t : job.triangles) {
      ++n.triangles;
      const auto rec = setup(t);
      if (!static_cast<bool>(rec.valid)) continue;
      ++n.valid_triangles;
      walk(job, rec, frame, n);
    }
    return n;
  }

  // setup_in_order() (raster/setup.hpp): run_setup() with every step's number a constant.
  //
  // The walk, the span fill and the pixel shading below are each out of line with every
  // callee inlined into them (gnu::flatten), so that the compiler sees the datapath
  // functions' constant arguments and folds them.
  static triangle_record<C, V> setup(const input_triangle<C, V>& t) {
    not_tracing();
    return setup_in_order<C>(t);
  }

 private:
  using depth_format = depth_format_of<C::spec.depth_bits>;
  static constexpr int per_word = colour_group_pixels<C>;
  static_assert(depth_format::pixels_per_word == per_word && C::lanes == per_word,
                "colour_csim: a bank word's pixels together, as many as its depth word holds, as the colour fill "
                "(raster/colour_fill.hpp)");

  // The C-sim runs outside tracing (a datapath function traced here would record into the
  // active builder's netlist); once this has checked it, the compiler knows that no builder
  // is active, and every hls::scope in the inlined datapath functions (a test of the active
  // builder) folds away.
  static void not_tracing() {
    if (hls::net::builder::active() != nullptr) [[unlikely]] detail::csim_while_tracing();
  }

  [[gnu::flatten, gnu::noinline]] void walk(const colour_frame_job<C>& job, const triangle_record<C, V>& rec,
                                            std::vector<std::uint32_t>& frame, colour_counts& n) {
    auto natural = [](const auto& a, const auto& b) { return a * b; };
    for (auto w = walk_start<C>(rec, natural); !static_cast<bool>(walk_done<C>(rec, w)); w = walk_next<C>(rec, w)) {
      hls::uint<1> nonempty;
      const auto s = walk_span<C>(rec, w, triangle_id<C, V>(0), nonempty);
      if (!static_cast<bool>(nonempty)) continue;
      ++n.spans;
      fill_span(job, rec, static_cast<int>(s.y.to_uint64()), static_cast<int>(s.x0.to_uint64()), static_cast<int>(s.x1.to_uint64()),
                frame, n);
    }
  }

  // One pixel's colour: Gouraud, times the texel where textured (MODULATE).
  [[gnu::flatten, gnu::noinline]] pixel<P, V> shade_pixel(const colour_frame_job<C>& job, const triangle_record<C, V>& rec,
                                                          const colour_fragment<C, V>& f, colour_counts& n) const {
    not_tracing();
    auto c = f.colour;
    if (static_cast<bool>(rec.shading.textured)) {
      ++n.textured;
      const auto uv = perspective_divide<colour_divider>(divide_request(f.s, f.t, f.q, rec.shading.texture));
      const auto texel = sample_texel<colour_texel_format<C>>(texture_request(uv, rec.shading.texture), [&](const hls::uint<texture_word_bits, V>& w) {
        const auto i = static_cast<std::size_t>(w.to_uint64());
        return hls::uint<32, V>(i < job.texture_words.size() ? job.texture_words[i] : 0);
      });
      c = modulate(c, texel);
    }
    return colour_pixel<C>(c);
  }

  // A span's pixels a bank word at a time (a pair, or one), as the colour fill emits them: the
  // planes at the span's first word (values_at_group), the second pixel of a pair
  // (values_in_lane), the next word (values_step by its pixels).
  [[gnu::flatten, gnu::noinline]] void fill_span(const colour_frame_job<C>& job, const triangle_record<C, V>& rec, int y, int x0,
                                                 int x1, std::vector<std::uint32_t>& frame, colour_counts& n) {
    not_tracing();
    int pair_x = x0 - x0 % per_word;
    std::size_t word = static_cast<std::size_t>(y * C::width + pair_x) / per_word;
    auto lane0 = values_at_group<C>(rec.planes, hls::uint<C::x_bits, V>(pair_x), line_y<C, V>(y), natural_product{});
    auto& fragments = fragments_;
    for (;;) {
      typename depth_csim<depth_format>::depths depth{};
      typename depth_csim<depth_format>::mask covered{};
      for (int k = 0; k < per_word; ++k) {
        const int x = pair_x + k;
        if (x < x0 || x > x1) continue;
        const auto kk = static_cast<std::size_t>(k);
        covered[kk] = true;
        fragments[kk] = fragment_of<C>(values_in_lane<C>(lane0, rec.planes, k));
        depth[kk] = fragments[kk].depth;
        ++n.fragments;
      }
      const auto pass = depth_.test(word, depth, covered, job.depth_function, job.depth_write, (1u << depth_format::bits) - 1);
      if (std::find(pass.begin(), pass.end(), true) != pass.end()) {
        auto px = unpack_word<P>(frame[word]);
        for (int k = 0; k < per_word; ++k) {
          if (!pass[static_cast<std::size_t>(k)]) continue;
          ++n.passed;
          px[static_cast<std::size_t>(k)] = shade_pixel(job, rec, fragments[static_cast<std::size_t>(k)], n);
        }
        frame[word] = static_cast<std::uint32_t>(pack_word<P>(px).to_uint64());
      }
      pair_x += per_word;
      if (pair_x > x1) break;
      ++word;
      lane0 = values_step<C>(lane0, rec.planes, per_word);
    }
  }

  depth_csim<depth_format> depth_;
  // A pair's fragments, kept here rather than cleared for every pair: a pixel's fragment is
  // written before it is read, and read only where the pixel is covered.
  std::array<colour_fragment<C, V>, per_word> fragments_;
};

}  // namespace tailor::raster
