// Prints a traced design as readable, lint-clean Verilog-2005, one file per module, and the
// C++ port adapter that the co-simulation harness uses for the Verilated model.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hls/netlist.hpp"

namespace hls::net {

// Test-only: print the n-th node of kind `from` (in emission order) with the operator of
// `to`, so a test can prove that the harness catches a broken emitter.
struct injected_fault {
  op from = op::add;
  op to = op::sub;
  int occurrence = 0;
};

struct emit_options {
  std::string command;  // the command that regenerates the file, for the header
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

// A header that maps the top module's port indices to the members of the Verilated class.
std::string emit_rtl_adapter(const design& d, const std::string& model_class, const std::string& adapter_name);

}  // namespace hls::net
