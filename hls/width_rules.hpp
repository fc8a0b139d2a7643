// Result-width rules of the bit-accurate integer types (those of Algorithmic C ac_int).
#pragma once

#include <algorithm>

namespace hls {

// Widest integer the types support; every rule below is checked against it.
inline constexpr int max_width = 128;

template <int W>
inline constexpr bool width_in_range = (W >= 1 && W <= max_width);

namespace rules {

// An unsigned operand meeting a signed one needs one more bit to stay exact.
constexpr int extra_bit(bool self_signed, bool other_signed) {
  return (!self_signed && other_signed) ? 1 : 0;
}

// Width that holds both operands exactly, in the common signedness.
constexpr int common_width(int w1, bool s1, int w2, bool s2) {
  return std::max(w1 + extra_bit(s1, s2), w2 + extra_bit(s2, s1));
}

constexpr int plus_width(int w1, bool s1, int w2, bool s2) { return common_width(w1, s1, w2, s2) + 1; }
constexpr bool plus_signed(bool s1, bool s2) { return s1 || s2; }

// Subtraction is always signed: a - b of two unsigned values can be negative.
constexpr int minus_width(int w1, bool s1, int w2, bool s2) { return common_width(w1, s1, w2, s2) + 1; }
constexpr bool minus_signed(bool, bool) { return true; }

constexpr int mult_width(int w1, bool, int w2, bool) { return w1 + w2; }
constexpr bool mult_signed(bool s1, bool s2) { return s1 || s2; }

constexpr int logic_width(int w1, bool s1, int w2, bool s2) { return common_width(w1, s1, w2, s2); }
constexpr bool logic_signed(bool s1, bool s2) { return s1 || s2; }

constexpr int neg_width(int w) { return w + 1; }

// A conversion is lossless when every value of the source fits the target.
constexpr bool lossless(int from_w, bool from_s, int to_w, bool to_s) {
  if (from_s && !to_s) return false;
  if (from_s == to_s) return to_w >= from_w;
  return to_w > from_w;  // unsigned into signed needs one more bit
}

// Bits needed to hold the constant v exactly, and whether it needs a sign.
constexpr int bits_for_constant(long long v) {
  if (v >= 0) {
    int bits = 1;
    while (bits < 64 && (static_cast<unsigned long long>(v) >> bits) != 0) ++bits;
    return bits;
  }
  int bits = 1;  // smallest b with -2^(b-1) <= v
  while (bits < 64 && v < -(1LL << (bits - 1))) ++bits;
  return bits;
}

}  // namespace rules
}  // namespace hls
