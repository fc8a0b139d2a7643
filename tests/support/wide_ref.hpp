// A 256-bit two's-complement reference integer for tests: exact for every hls result
// (at most 128 bits), written without the types under test.
#pragma once

#include <array>
#include <cstdint>

namespace tailor::test {

using u128 = unsigned __int128;

struct wide {
  std::array<std::uint64_t, 4> w{};  // little-endian limbs

  static wide from_bits(u128 bits, int width, bool is_signed) {
    wide r;
    if (width < 128) bits &= (u128{1} << width) - 1;
    const bool negative = is_signed && ((bits >> (width - 1)) & 1);
    if (negative && width < 128) bits |= ~((u128{1} << width) - 1);
    r.w[0] = static_cast<std::uint64_t>(bits);
    r.w[1] = static_cast<std::uint64_t>(bits >> 64);
    const std::uint64_t fill = negative ? ~std::uint64_t{0} : 0;
    r.w[2] = r.w[3] = fill;
    return r;
  }
  static wide from_int(long long v) { return from_bits(static_cast<u128>(static_cast<__int128>(v)), 128, true); }

  bool negative() const { return w[3] >> 63; }

  friend wide operator+(const wide& a, const wide& b) {
    wide r;
    unsigned __int128 carry = 0;
    for (int i = 0; i < 4; ++i) {
      const unsigned __int128 s = static_cast<unsigned __int128>(a.w[i]) + b.w[i] + carry;
      r.w[i] = static_cast<std::uint64_t>(s);
      carry = s >> 64;
    }
    return r;
  }
  friend wide operator~(const wide& a) {
    wide r;
    for (int i = 0; i < 4; ++i) r.w[i] = ~a.w[i];
    return r;
  }
  friend wide operator-(const wide& a) { return ~a + from_int(1); }
  friend wide operator-(const wide& a, const wide& b) { return a + (-b); }
  friend wide operator*(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < 4; ++i) {
      unsigned __int128 carry = 0;
      for (int j = 0; i + j < 4; ++j) {
        const unsigned __int128 p = static_cast<unsigned __int128>(a.w[i]) * b.w[j] + r.w[i + j] + carry;
        r.w[i + j] = static_cast<std::uint64_t>(p);
        carry = p >> 64;
      }
    }
    return r;
  }
  friend wide operator&(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < 4; ++i) r.w[i] = a.w[i] & b.w[i];
    return r;
  }
  friend wide operator|(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < 4; ++i) r.w[i] = a.w[i] | b.w[i];
    return r;
  }
  friend wide operator^(const wide& a, const wide& b) {
    wide r;
    for (int i = 0; i < 4; ++i) r.w[i] = a.w[i] ^ b.w[i];
    return r;
  }
  friend bool operator==(const wide& a, const wide& b) { return a.w == b.w; }
  friend bool operator<(const wide& a, const wide& b) {
    if (a.negative() != b.negative()) return a.negative();
    for (int i = 3; i >= 0; --i) {
      if (a.w[i] != b.w[i]) return a.w[i] < b.w[i];
    }
    return false;
  }
  // Whether this value is representable in `width` bits of the given signedness.
  bool fits(int width, bool is_signed) const {
    if (!is_signed && negative()) return false;
    const wide back = from_bits(low_bits(width), width, is_signed);
    return back == *this;
  }
  u128 low_bits(int width) const {
    u128 v = (static_cast<u128>(w[1]) << 64) | w[0];
    return width >= 128 ? v : v & ((u128{1} << width) - 1);
  }
};

}  // namespace tailor::test
