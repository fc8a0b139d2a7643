// One view of a block under co-simulation: the cycle model, the netlist interpreter, or the
// Verilated RTL, behind the same port-by-index interface.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hls/block.hpp"
#include "hls/interpreter.hpp"

namespace tailor::tb {

using hls::u128;

struct port_info {
  std::string name;
  int width = 1;
  bool is_signed = false;
};

class view {
 public:
  virtual ~view() = default;
  virtual std::string name() const = 0;
  virtual void set_input(std::size_t i, u128 bits) = 0;
  // Settles the combinational logic for the current inputs (clock low).
  virtual void eval() = 0;
  virtual u128 output(std::size_t i) const = 0;
  // The rising clock edge; reset is the value of rst at that edge.
  virtual void clock(bool reset) = 0;
};

// The cycle model: a block of the value domain.
class value_view final : public view {
 public:
  explicit value_view(std::unique_ptr<hls::block_base> b) : b_(std::move(b)) {}
  std::string name() const override { return "cycle model"; }
  void set_input(std::size_t i, u128 bits) override { b_->inputs().at(i).access->poke(bits); }
  void eval() override { b_->tick(); }
  u128 output(std::size_t i) const override { return b_->outputs().at(i).access->peek(); }
  void clock(bool reset) override { b_->commit(reset); }
  hls::block_base& block() { return *b_; }

 private:
  std::unique_ptr<hls::block_base> b_;
};

// The traced netlist, run by the interpreter.
class netlist_view final : public view {
 public:
  explicit netlist_view(const hls::net::design& d) : design_(d), interp_(design_) {}
  std::string name() const override { return "netlist"; }
  void set_input(std::size_t i, u128 bits) override { interp_.set_input(i, bits); }
  void eval() override { interp_.eval(); }
  u128 output(std::size_t i) const override { return interp_.output(i); }
  void clock(bool reset) override { interp_.clock(reset); }

 private:
  hls::net::design design_;
  hls::net::interpreter interp_;
};

}  // namespace tailor::tb
