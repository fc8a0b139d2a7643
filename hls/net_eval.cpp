// Bit-level meaning of every netlist operator, written independently of the C++ integer types
// so that the interpreter is a second opinion on them.
#include "hls/net_eval.hpp"

#include <stdexcept>

namespace hls::net {

namespace {

bool less(u128 a, u128 b, int width, bool is_signed) {
  if (is_signed) return as_signed_bits(a, width) < as_signed_bits(b, width);
  return a < b;
}

u128 shift_left(u128 a, u128 amount, int width) {
  if (amount >= static_cast<u128>(width)) return 0;
  return (a << static_cast<int>(amount)) & mask(width);
}

u128 shift_right(u128 a, u128 amount, int width, bool is_signed) {
  if (is_signed) {
    const int by = amount >= static_cast<u128>(width) ? width - 1 : static_cast<int>(amount);
    return static_cast<u128>(as_signed_bits(a, width) >> by) & mask(width);
  }
  if (amount >= static_cast<u128>(width)) return 0;
  return a >> static_cast<int>(amount);
}

}  // namespace

u128 evaluate(const node& n, const std::vector<node>& nodes, const u128* values) {
  const int w = n.width;
  const u128 m = mask(w);
  auto in = [&](int i) { return values[n.in[static_cast<std::size_t>(i)]]; };
  auto in_node = [&](int i) -> const node& { return nodes[n.in[static_cast<std::size_t>(i)]]; };
  switch (n.kind) {
    case op::constant: return n.value & m;
    case op::add: return (in(0) + in(1)) & m;
    case op::sub: return (in(0) - in(1)) & m;
    case op::mul: return (in(0) * in(1)) & m;
    case op::neg: return (u128{0} - in(0)) & m;
    case op::bit_not: return ~in(0) & m;
    case op::bit_and: return in(0) & in(1);
    case op::bit_or: return in(0) | in(1);
    case op::bit_xor: return in(0) ^ in(1);
    case op::shl: return shift_left(in(0), static_cast<u128>(n.param), w);
    case op::shr: return shift_right(in(0), static_cast<u128>(n.param), w, n.is_signed);
    case op::shl_var: return shift_left(in(0), in(1), w);
    case op::shr_var: return shift_right(in(0), in(1), w, n.is_signed);
    case op::eq: return in(0) == in(1) ? 1 : 0;
    case op::ne: return in(0) != in(1) ? 1 : 0;
    case op::lt: return less(in(0), in(1), in_node(0).width, in_node(0).is_signed) ? 1 : 0;
    case op::le: return less(in(1), in(0), in_node(0).width, in_node(0).is_signed) ? 0 : 1;
    case op::mux: return in(0) ? in(1) : in(2);
    case op::slice: return (in(0) >> n.param) & m;
    case op::concat: {
      u128 r = 0;
      for (std::size_t i = 0; i < n.in.size(); ++i) {
        const node& part = nodes[n.in[i]];
        r = (part.width >= 128 ? 0 : r << part.width) | values[n.in[i]];
      }
      return r & m;
    }
    case op::resize: return resize_bits(in(0), in_node(0).width, in_node(0).is_signed, w);
    case op::reduce_and: return in(0) == mask(in_node(0).width) ? 1 : 0;
    case op::reduce_or: return in(0) != 0 ? 1 : 0;
    case op::reduce_xor: {
      u128 v = in(0);
      int parity = 0;
      while (v) {
        parity ^= 1;
        v &= v - 1;
      }
      return static_cast<u128>(parity);
    }
    case op::input:
    case op::reg:
    case op::mem_rdata:
    case op::inst_out: break;
  }
  throw std::logic_error(std::string("hls: evaluate() called on source node ") + op_name(n.kind));
}

}  // namespace hls::net
