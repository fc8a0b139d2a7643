// Test-only faults for proving that a co-simulation catches a broken emitter: the n-th live
// operator of one kind becomes another in the netlist that is emitted.
#pragma once

#include <string>

#include "hls/netlist.hpp"

namespace hls::net {

// Changes the n-th live node of kind `from` (modules children first, nodes in netlist order;
// every one when n is every_occurrence) into the operator `to`.
struct injected_fault {
  static constexpr int every_occurrence = -1;
  op from = op::add;
  op to = op::sub;
  int occurrence = 0;
};

// FROM:TO, FROM:TO:n or FROM:TO:all, with the operators' netlist names (op_name: add, sub,
// eq, ne ...); std::invalid_argument names what is wrong.
injected_fault parse_injected_fault(const std::string& text);

// The design with the fault applied; only what is printed from it (the Verilog) is faulty.
design with_fault(design d, const injected_fault& fault);

}  // namespace hls::net
