// The depth buffer untimed: the depth unit's word functions over a bank held in a vector, one item at a time.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "raster/depth_test.hpp"

namespace tailor::raster {

namespace detail {
[[noreturn, gnu::cold, gnu::noinline]] inline void word_beyond_the_buffer(std::size_t word, std::size_t words) {
  throw std::out_of_range("depth_csim: word " + std::to_string(word) + " is beyond the buffer's " + std::to_string(words) +
                          " words");
}
}  // namespace detail

// What the depth unit computes, without its timing: the same stored_depths(), depth_passes()
// and depth_word() on the same word format, and the same tags and real clears.
template <class F>
class depth_csim {
 public:
  using V = hls::value_domain;
  using depths = word_depths<F, V>;
  using mask = std::array<bool, F::pixels_per_word>;

  explicit depth_csim(std::size_t words) : words_(words, 0), tags_(F::tag_in_word ? 0 : words, 0) {
    if (words == 0) throw std::invalid_argument("depth_csim: a depth buffer needs at least one word");
  }

  // A new frame: the next tag, or after the last one a real clear (every tag to 0).
  void new_frame() {
    if (tag_ == F::last_tag) {
      clear();
      tag_ = 1;
      ++clears_;
    } else {
      ++tag_;
    }
  }

  // Tests the covered pixels of one word and writes the word back as the unit does.
  mask test(std::size_t word, const depths& depth, const mask& covered, depth_func func, bool write_enable,
            std::uint64_t clear_depth) {
    const auto stored = read(word, clear_depth);
    const auto code = depth_func_code<V>(func);
    mask pass{};
    depths merged = stored;
    bool written = false;
    for (std::size_t k = 0; k < pass.size(); ++k) {
      pass[k] = covered[k] && static_cast<bool>(depth_passes(depth[k], stored[k], code));
      if (pass[k] && write_enable) {
        merged[k] = depth[k];
        written = true;
      }
    }
    if (written) {
      words_[word] = static_cast<std::uint32_t>(depth_word<F>(merged, hls::uint<F::tag_bits, V>::from_raw(tag_)).to_uint64());
      if constexpr (!F::tag_in_word) tags_[word] = static_cast<std::uint8_t>(tag_);
    }
    return pass;
  }

  // The depths a word holds in this frame (the clear depth where its tag is not the frame's).
  depths read(std::size_t word, std::uint64_t clear_depth) const {
    if (word >= words_.size()) [[unlikely]] detail::word_beyond_the_buffer(word, words_.size());
    const auto stored_word = hls::uint<32, V>::from_raw(words_[word]);
    std::uint64_t stored_tag = 0;
    if constexpr (F::tag_in_word) {
      stored_tag = word_tag<F>(stored_word).to_uint64();
    } else {
      stored_tag = tags_[word];
    }
    return stored_depths<F>(stored_word, hls::uint<1, V>::from_raw(stored_tag == tag_ ? 1 : 0), hls::uint<F::bits, V>(clear_depth));
  }

  // Clears for real, as after reset.
  void clear() {
    if constexpr (F::tag_in_word) {
      std::fill(words_.begin(), words_.end(), 0);
    } else {
      std::fill(tags_.begin(), tags_.end(), 0);
    }
  }

  unsigned tag() const { return tag_; }
  std::uint64_t clears() const { return clears_; }
  const std::vector<std::uint32_t>& words() const { return words_; }

 private:
  std::vector<std::uint32_t> words_;
  std::vector<std::uint8_t> tags_;
  unsigned tag_ = 1;
  std::uint64_t clears_ = 0;
};

}  // namespace tailor::raster
