// The depth test: GL's eight comparison functions, and the depth bank's word formats with frame tags.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include "hls/hls.hpp"

namespace tailor::raster {

using namespace hls::literals;

// GL's comparison functions, numbered as GL numbers them from GL_NEVER (0x0200), so that
// the 3-bit code is the test itself: bit 0 passes an incoming depth less than the stored
// one, bit 1 an equal one, bit 2 a greater one (LEQUAL = less | equal = 3, NOTEQUAL = 5).
enum class depth_func { never, less, equal, lequal, greater, notequal, gequal, always };

inline constexpr int depth_func_bits = 3;
inline constexpr unsigned gl_never = 0x0200;

inline const char* depth_func_name(depth_func f) {
  static const char* names[] = {"NEVER", "LESS", "EQUAL", "LEQUAL", "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS"};
  return names[static_cast<int>(f)];
}

// GL_NEVER .. GL_ALWAYS (0x0200 .. 0x0207) to the function; anything else is refused.
inline depth_func depth_func_from_gl(unsigned gl) {
  if (gl < gl_never || gl > gl_never + 7) {
    throw std::invalid_argument(
        fmt::format("depth_func_from_gl: {:#06x} is not a GL comparison function (GL_NEVER 0x0200 .. GL_ALWAYS 0x0207)", gl));
  }
  return static_cast<depth_func>(gl - gl_never);
}

template <class D>
hls::uint<depth_func_bits, D> depth_func_code(depth_func f) {
  return hls::uint<depth_func_bits, D>(static_cast<int>(f));
}

// Whether `incoming` passes against `stored` under the function code `func`.
template <class A, class B, class F>
auto depth_passes(const A& incoming, const B& stored, const F& func) {
  const auto less = hls::name(incoming < stored, "less");
  const auto equal = hls::name(incoming == stored, "equal");
  const auto greater = hls::name(incoming > stored, "greater");
  return hls::name((hls::bit<0>(func) & less) | (hls::bit<1>(func) & equal) | (hls::bit<2>(func) & greater), "passes");
}

// A depth buffer's word format. 24-bit depth: one pixel a word, the frame tag in the top 8
// bits (depth 23:0). 16-bit depth: two pixels a word (the lower x in 15:0), no room for a tag
// in the word, so each word's tag is kept on chip, TagBits of block RAM a word. A word whose
// tag is not the current frame's reads as the clear depth. Tag 0 is never a frame's: a real
// clear sets every tag to 0, and frames use tags 1 .. 2^TagBits - 1.
template <int Bits, int TagBits>
struct depth_format {
  static_assert(Bits == 16 || Bits == 24,
                "depth_format: 16-bit depth (two a word, tags on chip) or 24-bit depth (one a word, an 8-bit tag in it)");
  static_assert(Bits != 24 || TagBits == 8, "depth_format: 24-bit depth leaves exactly 8 bits of the word for the tag");
  static_assert(TagBits >= 1 && TagBits <= 8, "depth_format: tags of 1 to 8 bits");
  static constexpr int bits = Bits;
  static constexpr int tag_bits = TagBits;
  static constexpr int pixels_per_word = Bits == 16 ? 2 : 1;
  static constexpr bool tag_in_word = Bits == 24;
  static constexpr int last_tag = (1 << TagBits) - 1;
  // Frames between real clears: each uses a tag of its own, 1 .. last_tag.
  static constexpr int frames_per_clear = last_tag;
  static std::string name() { return "d" + std::to_string(Bits); }
};

using depth16 = depth_format<16, 4>;
using depth24 = depth_format<24, 8>;

// The format of a depth buffer of Bits bits (a configuration's depth_bits).
template <int Bits>
using depth_format_of = std::conditional_t<Bits == 24, depth24, depth16>;

template <class F, class D>
using word_depths = std::array<hls::uint<F::bits, D>, F::pixels_per_word>;

// The tag stored in a word (24-bit depth only; 16-bit depth keeps its tags on chip).
template <class F, class D>
hls::uint<F::tag_bits, D> word_tag(const hls::uint<32, D>& word) {
  static_assert(F::tag_in_word, "word_tag: only 24-bit depth words hold their tag");
  return hls::bits<31, 24>(word);
}

// The depths a word holds for the current frame: the stored ones if its tag is current,
// else the clear depth for every pixel.
template <class F, class D>
word_depths<F, D> stored_depths(const hls::uint<32, D>& word, const hls::uint<1, D>& current,
                                const hls::uint<F::bits, D>& clear) {
  word_depths<F, D> out;
  out[0] = hls::name(hls::select(current, hls::bits<F::bits - 1, 0>(word), clear), "stored_0");
  if constexpr (F::pixels_per_word == 2) out[1] = hls::name(hls::select(current, hls::bits<31, 16>(word), clear), "stored_1");
  return out;
}

// The word for the depths, with the frame's tag (24-bit) or without one (16-bit).
template <class F, class D>
hls::uint<32, D> depth_word(const word_depths<F, D>& depth, [[maybe_unused]] const hls::uint<F::tag_bits, D>& tag) {
  if constexpr (F::tag_in_word) {
    return hls::cat(tag, depth[0]);
  } else {
    return hls::cat(depth[1], depth[0]);
  }
}

}  // namespace tailor::raster
