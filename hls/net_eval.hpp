// Semantics of each netlist operator on raw bits: the interpreter and constant folding use it.
#pragma once

#include "hls/netlist.hpp"

namespace hls::net {

constexpr u128 mask(int width) { return width >= 128 ? ~u128{0} : (u128{1} << width) - 1; }

// Bits of a value of the given width read as a two's-complement number.
constexpr i128 as_signed_bits(u128 bits, int width) {
  if (width >= 128) return static_cast<i128>(bits);
  const u128 sign = u128{1} << (width - 1);
  return static_cast<i128>((bits ^ sign) - sign);
}

// Extends or truncates `bits` of width `from` (signedness `from_signed`) to `to` bits.
constexpr u128 resize_bits(u128 bits, int from, bool from_signed, int to) {
  if (from_signed && to > from) return static_cast<u128>(as_signed_bits(bits, from)) & mask(to);
  return bits & mask(to);
}

// Value of node n given the values of its operands (operand i at values[n.in[i]]).
u128 evaluate(const node& n, const std::vector<node>& nodes, const u128* values);

}  // namespace hls::net
