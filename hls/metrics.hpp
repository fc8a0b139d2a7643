// Size and depth of a traced design without synthesis: node counts, state bits, and the
// longest combinational path in a unit-delay model.
//
// Delay model (one unit is roughly one LUT level): wiring (resize, slice, concat, constant
// shifts) 0; a bitwise operator or multiplexer 1; a reduction of w bits ceil(log4 w); an
// adder, subtractor or comparison of w bits 1 + w/16 (a carry chain); a multiplier 3 up to
// 18x18 bits (a DSP) and 3 + log2 of the width above; a barrel shifter log2 w. Paths start
// at inputs, registers, memory outputs and instance outputs, and end at outputs, register
// inputs, memory ports and instance inputs.
#pragma once

#include <map>
#include <string>

#include "hls/netlist.hpp"

namespace hls::net {

struct module_metrics {
  std::string name;
  long long nodes = 0;             // live operator nodes (sources, constants and dead logic excluded)
  std::map<std::string, long long> nodes_by_op;
  long long register_bits = 0;
  long long pipeline_register_bits = 0;
  long long memory_bits = 0;
  long long instances = 0;
  int longest_path = 0;  // in delay units
  std::string longest_path_end;  // where it ends
};

struct design_metrics {
  std::vector<module_metrics> modules;
  // Totals over the hierarchy of the top module (an instance counts its module again).
  long long total_nodes = 0, total_register_bits = 0, total_memory_bits = 0;
  int longest_path = 0;
};

int delay_of(const node& n, const std::vector<node>& nodes);
module_metrics measure(const module& m);
design_metrics measure(const design& d);
std::string to_text(const design_metrics& m);

}  // namespace hls::net
