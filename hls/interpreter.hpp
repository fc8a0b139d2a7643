// Runs a traced design cycle by cycle from its netlist, as the emitted Verilog would.
//
// Usage per cycle: set_input(...) for every input, eval(), read output(...), clock(reset).
// Memories behave as the emitted templates: an out-of-range read returns 0 and an
// out-of-range write is dropped (the value domain reports both as violations).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hls/netlist.hpp"

namespace hls::net {

class interpreter {
 public:
  explicit interpreter(const design& d);
  ~interpreter();
  interpreter(const interpreter&) = delete;
  interpreter& operator=(const interpreter&) = delete;

  const module& top() const;
  void set_input(std::size_t index, u128 bits);
  u128 output(std::size_t index) const;
  void eval();
  void clock(bool reset);
  // Value of a node of the top module after eval(), for debugging.
  u128 node_value(std::uint32_t id) const;
  // Nodes evaluated per eval(), over the whole hierarchy (a cost measure).
  std::size_t node_count() const;

 private:
  struct state;
  std::unique_ptr<state> root_;
};

}  // namespace hls::net
