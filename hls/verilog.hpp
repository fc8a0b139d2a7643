// Prints a traced design as readable, lint-clean Verilog-2005, one file per module, and the
// C++ port adapter that the co-simulation harness uses for the Verilated model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hls/netlist.hpp"

namespace hls::net {

// Test-only: print the n-th node of kind `from` (in emission order; every one when n is
// every_occurrence) with the operator of `to`, so a test can prove that the harness catches a
// broken emitter.
struct injected_fault {
  static constexpr int every_occurrence = -1;
  op from = op::add;
  op to = op::sub;
  int occurrence = 0;
};
// FROM:TO, FROM:TO:n or FROM:TO:all, with the operators' netlist names (op_name: add, sub,
// eq, ne ...); std::invalid_argument names what is wrong.
injected_fault parse_injected_fault(const std::string& text);

struct emit_options {
  std::string command;  // the command that regenerates the file, for the header
  // The program that produced the file, for the header; empty: a direct call of emit_verilog.
  std::string generator;
  std::optional<injected_fault> fault;
};

struct emitted_file {
  std::string file_name;  // <module>.v
  std::string module_name;
  std::string text;
};

std::vector<emitted_file> emit_verilog(const design& d, const emit_options& options = {});

// Whether the emitted module has clk and rst ports (it, or a child, holds state).
bool needs_clock(const design& d, const module& m);

// A header that maps the top module's port indices to the members of the Verilated class;
// `generator` names the program that wrote it, for its first line.
std::string emit_rtl_adapter(const design& d, const std::string& model_class, const std::string& adapter_name,
                             const std::string& generator = "hls::net::emit_rtl_adapter");

}  // namespace hls::net
