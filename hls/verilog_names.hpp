// Names in the emitted Verilog: every name that reaches a module, from the source or made
// up, is legal in Verilog-2005 and SystemVerilog (IEEE 1800-2017) and reaches the C++ of a
// Verilated model unchanged, so the model, the adapter and the source agree on it.
#pragma once

#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "hls/netlist.hpp"

namespace hls::net {

// A keyword of Verilog-2005 or SystemVerilog 2017, a C++20 keyword, a word Verilator renames
// in its C++ (SYMRSVDWORD), a member of the Verilated model class, the clock and reset ports
// every clocked module has, or the emitter's lint sink _unused (docs/verilog.md, "Names").
bool is_reserved_name(std::string_view name);

// The source name as a Verilog identifier: characters outside [A-Za-z0-9_] become '_', runs
// of '_' become one (Verilator encodes "__" in its C++), a leading digit gets "n_", and a
// reserved word gets a trailing '_' (`reg` becomes `reg_`, `switch` becomes `switch_`).
std::string legal_name(std::string_view raw);

// Hands out distinct legal names within one module: a name already taken gets _2, _3, ...
class name_claims {
 public:
  explicit name_claims(std::set<std::string> taken = {}) : taken_(std::move(taken)) {}
  std::string claim(std::string_view wanted) { return claim(wanted, {}); }
  // A name that is not in `avoid` either (an instance's name: not one of its module's signals).
  std::string claim(std::string_view wanted, const std::set<std::string>& avoid);
  void reserve(const std::string& name) { taken_.insert(name); }
  const std::set<std::string>& taken() const { return taken_; }

 private:
  std::set<std::string> taken_;
};

// The names of a module's ports in the Verilog, in port order (inputs, then outputs): the
// module, its parent's instance and the C++ adapter all use these. The module's own name is
// not a port name: Verilator hides a signal named like its module (VARHIDDEN), and cannot
// Verilate one of the top module.
struct port_names {
  std::vector<std::string> inputs, outputs;
};
port_names verilog_port_names(const module& m);

// The module's name in the Verilog (and its file, <name>.v).
std::string verilog_module_name(const module& m);

}  // namespace hls::net
