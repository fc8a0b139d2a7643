// The Verilated RTL as a co-simulation view, through the port adapter that tailor-gen emits;
// it can write an FST waveform of every signal.
#pragma once

#include <verilated.h>
#include <verilated_fst_c.h>

#include <memory>

#include "tb/view.hpp"

namespace tailor::tb {

template <class Adapter>
class rtl_view final : public view {
  using model = typename Adapter::model;

 public:
  explicit rtl_view(const std::string& fst_path = {}) : context_(std::make_unique<VerilatedContext>()) {
    context_->debug(0);
    context_->randReset(0);  // registers without reset start at zero, as in the other views
    if (!fst_path.empty()) context_->traceEverOn(true);
    model_ = std::make_unique<model>(context_.get(), "dut");
    if (!fst_path.empty()) {
      trace_ = std::make_unique<VerilatedFstC>();
      model_->trace(trace_.get(), 99);
      trace_->open(fst_path.c_str());
    }
    Adapter::set_clock(*model_, false);
    Adapter::set_reset(*model_, false);
  }
  ~rtl_view() override {
    if (trace_) trace_->close();
    model_->final();
  }
  std::string name() const override { return "Verilated RTL"; }
  void set_input(std::size_t i, u128 bits) override { Adapter::poke(*model_, i, bits); }
  void eval() override {
    Adapter::set_clock(*model_, false);
    model_->eval();
    dump();
  }
  u128 output(std::size_t i) const override { return Adapter::peek(*model_, i); }
  void clock(bool reset) override {
    Adapter::set_reset(*model_, reset);
    Adapter::set_clock(*model_, true);
    model_->eval();
    dump();
  }
  model& raw() { return *model_; }

 private:
  void dump() {
    if (trace_) trace_->dump(context_->time());
    context_->timeInc(1);
  }
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<model> model_;
  std::unique_ptr<VerilatedFstC> trace_;
};

}  // namespace tailor::tb
