// How much of an emitted module's Verilog carries source names: its register and wire
// declarations, each named from the source or anonymous (a name the emitter made up).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hls::net {

// Anonymous: starts with '_' (`_mux_834`, the emitter's wires), or is an operator's name with
// its node number (`p10_mux58`, `shr_var873`: a pipeline register of an unnamed value),
// with or without a claim's suffix (`_2`). Everything else came from the source.
bool is_anonymous_name(std::string_view name);

struct naming_figures {
  std::string module;
  int registers = 0, named_registers = 0;  // reg declarations (memories count as one)
  int wires = 0, named_wires = 0;          // wire declarations, not ports nor the lint sink _unused
  std::vector<std::string> anonymous;      // the anonymous names, in declaration order

  // The goal for a shipped module: every register named, at least half of the wires.
  bool meets_goal() const { return named_registers == registers && 2 * named_wires >= wires; }
};

// The figures of each module in a Verilog text as the emitter prints it (declarations one
// a line: `  reg  [7:0] name;`, `  wire [3:0] name = ...;`).
std::vector<naming_figures> count_names(std::string_view verilog);

}  // namespace hls::net
