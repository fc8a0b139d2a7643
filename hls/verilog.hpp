// Prints a traced design as readable, lint-clean Verilog-2005, one file per module.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "hls/fault_injection.hpp"
#include "hls/netlist.hpp"

namespace hls::net {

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
  // A register or pipeline value without a source name (the emitter made one up), one line each.
  std::vector<std::string> warnings;
};

std::vector<emitted_file> emit_verilog(const design& d, const emit_options& options = {});

// Whether the emitted module has clk and rst ports (it, or a child, holds state).
bool needs_clock(const design& d, const module& m);

}  // namespace hls::net
