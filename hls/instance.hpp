// A child block inside a parent: a Verilog instance in the emitted design.
//
//   hls::instance<mac<D>> m{this, "m"};
//   m->a = x;  m.tick();  auto y = m->acc;   // drive inputs, run the child's behaviour(), read outputs
//
// tick() must be called once in the parent's behaviour(), outside when() and pipeline bodies.
// The parent may read outputs after tick() and set inputs later in its behaviour(), as
// valid/ready handshakes between siblings need: the child takes the inputs its parent has
// given when the parent's behaviour() ends (the cycle model runs the parent's behaviour() again
// until they stop changing; the Verilog is wires). Inputs the parent leaves undriven read
// zero.
#pragma once

#include "hls/block.hpp"
#include "hls/builder.hpp"

namespace hls {

template <class B>
class instance : public member_base {
 public:
  // Extra arguments go to the child's constructor (its run-time parameters).
  template <class... Args>
  instance(block_base* owner, std::string name, Args&&... args)
      : name_(std::move(name)), inner_(std::forward<Args>(args)...) {
    owner->add_member(this);
    owner->add_child(this);
    inner_.attach_to(owner, name_);
  }
  instance(const instance&) = delete;

  B* operator->() { return &inner_; }
  const B* operator->() const { return &inner_; }
  B& operator*() { return inner_; }

  void tick() {
    if constexpr (std::is_same_v<typename B::domain, value_domain>) {
      if (!kept_) inner_.run_as_child();
    } else {
      auto& b = net::builder::current();
      if (b.depth() != 0 || b.in_pipeline()) {
        throw net::trace_error("hls::instance '" + name_ + "': tick() inside when() or a pipeline body");
      }
      if (ticked_) throw net::trace_error("hls::instance '" + name_ + "': tick() called twice in a cycle");
      net::instance inst;
      inst.name = name_;
      inst.module_name = module_;
      const int index = static_cast<int>(b.mod().instances.size());
      for (std::size_t k = 0; k < inner_.outputs().size(); ++k) {
        const auto& p = inner_.outputs()[k];
        const auto id = b.source(net::op::inst_out, p.access->width(), p.access->is_signed(), index,
                                 static_cast<int>(k), name_ + "_" + p.name);
        inst.outputs.push_back(id);
        p.access->set_node(id);
      }
      b.mod().instances.push_back(std::move(inst));
      index_ = index;
      ticked_ = true;
    }
  }

  bool commit(bool reset) override {
    kept_ = false;
    return inner_.commit(reset);
  }
  void bind(net::builder&) override {
    for (const auto& p : inner_.inputs()) p.access->clear();
    for (const auto& p : inner_.outputs()) p.access->clear();
    ticked_ = false;
  }
  void record(net::builder& b) override {
    if (!ticked_) throw net::trace_error("hls::instance '" + name_ + "': tick() was not called");
    auto& inst = b.mod().instances[static_cast<std::size_t>(index_)];
    for (const auto& p : inner_.inputs()) inst.inputs.push_back(p.access->node());
  }
  // Another pass of the parent: a child that ran on the inputs it has now keeps its results
  // (a behaviour is a function of the state and the inputs) and is not run again.
  void begin_pass() override {
    kept_ = inner_.saw_its_inputs();
    inner_.restart_inputs();
    if (!kept_) inner_.begin_pass();
  }
  block_base* child() override { return &inner_; }
  const block_base* child() const override { return &inner_; }
  void set_child_module(const std::string& m) override { module_ = m; }

 private:
  std::string name_;
  std::string module_;
  bool ticked_ = false;
  bool kept_ = false;  // value domain: this pass reuses the child's results of the last
  int index_ = 0;
  B inner_;
};

}  // namespace hls
