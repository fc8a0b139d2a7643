// Netlist interpreter: evaluates nodes in id order (operands precede users), descending into
// an instance when its first output is needed, and clocks registers and memories.
#include "hls/interpreter.hpp"

#include <stdexcept>

#include "hls/net_eval.hpp"

namespace hls::net {

struct interpreter::state {
  const module* m = nullptr;
  std::vector<u128> values;
  std::vector<u128> inputs;
  std::vector<u128> regs;
  std::vector<std::vector<u128>> mems;
  std::vector<u128> mem_q;
  std::vector<std::unique_ptr<state>> children;
  std::vector<std::uint32_t> input_of_node;  // node id -> input index (none if not an input)
  std::vector<std::uint32_t> first_output;   // per instance: id of its first output node

  state(const design& d, const module& mod) : m(&mod) {
    values.assign(mod.nodes.size(), 0);
    inputs.assign(mod.inputs.size(), 0);
    regs.resize(mod.regs.size());
    for (std::size_t i = 0; i < mod.regs.size(); ++i) regs[i] = mod.regs[i].has_reset ? mod.regs[i].init : 0;
    for (const auto& mem : mod.memories) {
      std::vector<u128> words(static_cast<std::size_t>(mem.depth), 0);
      for (std::size_t i = 0; i < mem.init.size(); ++i) words[i] = mem.init[i] & mask(mem.width);
      mems.push_back(std::move(words));
    }
    mem_q.assign(mod.memories.size(), 0);
    input_of_node.assign(mod.nodes.size(), none);
    for (std::size_t i = 0; i < mod.inputs.size(); ++i) input_of_node[mod.inputs[i].node] = static_cast<std::uint32_t>(i);
    for (const auto& inst : mod.instances) {
      const module* child = d.find(inst.module_name);
      if (!child) throw std::logic_error("hls: instance of unknown module " + inst.module_name);
      children.push_back(std::make_unique<state>(d, *child));
      first_output.push_back(inst.outputs.empty() ? none : inst.outputs.front());
    }
  }

  void eval_child(std::size_t k) {
    const instance& inst = m->instances[k];
    state& c = *children[k];
    for (std::size_t i = 0; i < inst.inputs.size(); ++i) c.inputs[i] = values[inst.inputs[i]];
    c.eval();
  }

  // With instances, a parent may drive a child's input from a node made after the child's
  // outputs (valid/ready both ways): evaluate again until nothing changes.
  void eval() {
    if (children.empty()) {
      eval_pass();
      return;
    }
    std::vector<u128> before;
    for (int pass = 0; pass < 16; ++pass) {
      eval_pass();
      if (pass > 0 && values == before) return;
      before = values;
    }
    throw std::logic_error("hls: module " + m->name + " does not settle: a combinational loop through its instances");
  }

  void eval_pass() {
    const auto& nodes = m->nodes;
    for (std::size_t id = 0; id < nodes.size(); ++id) {
      const node& n = nodes[id];
      switch (n.kind) {
        case op::input: values[id] = inputs[input_of_node[id]] & mask(n.width); break;
        case op::reg: values[id] = regs[static_cast<std::size_t>(n.param)]; break;
        case op::mem_rdata: values[id] = mem_q[static_cast<std::size_t>(n.param)]; break;
        case op::inst_out: {
          const auto k = static_cast<std::size_t>(n.param);
          if (first_output[k] == id) eval_child(k);
          values[id] = children[k]->output(static_cast<std::size_t>(n.param2));
          break;
        }
        default: values[id] = evaluate(n, nodes, values.data()); break;
      }
    }
    for (std::size_t k = 0; k < children.size(); ++k) {
      if (first_output[k] == none) eval_child(k);
    }
  }

  u128 output(std::size_t i) const { return values[m->outputs[i].node]; }

  void clock(bool reset) {
    for (std::size_t i = 0; i < m->regs.size(); ++i) {
      const reg& r = m->regs[i];
      if (reset && r.has_reset) regs[i] = r.init & mask(r.width);
      else if (r.enable == none || values[r.enable]) regs[i] = values[r.next];
    }
    for (std::size_t i = 0; i < m->memories.size(); ++i) {
      const memory& mem = m->memories[i];
      auto& words = mems[i];
      const bool ren = mem.ren != none && values[mem.ren];
      const bool wen = mem.wen != none && values[mem.wen];
      const u128 ra = mem.raddr == none ? 0 : values[mem.raddr];
      const u128 wa = mem.waddr == none ? 0 : values[mem.waddr];
      const u128 wd = mem.wdata == none ? 0 : values[mem.wdata];
      auto read = [&](u128 a) { return a < words.size() ? words[static_cast<std::size_t>(a)] : u128{0}; };
      auto write = [&](u128 a) {
        if (a < words.size()) words[static_cast<std::size_t>(a)] = wd;
      };
      if (mem.kind == memory_kind::spram) {
        if (wen) write(wa);
        else if (ren) mem_q[i] = read(ra);
      } else {
        if (ren) mem_q[i] = (wen && wa == ra && mem.rdw == read_during_write::write_first) ? wd : read(ra);
        if (wen) write(wa);
      }
    }
    for (auto& c : children) c->clock(reset);
  }

  std::size_t count() const {
    std::size_t n = m->nodes.size();
    for (const auto& c : children) n += c->count();
    return n;
  }
};

interpreter::interpreter(const design& d) : root_(std::make_unique<state>(d, d.top())) {}
interpreter::~interpreter() = default;

const module& interpreter::top() const { return *root_->m; }
void interpreter::set_input(std::size_t index, u128 bits) { root_->inputs.at(index) = bits; }
u128 interpreter::output(std::size_t index) const { return root_->output(index); }
void interpreter::eval() { root_->eval(); }
void interpreter::clock(bool reset) { root_->clock(reset); }
u128 interpreter::node_value(std::uint32_t id) const { return root_->values.at(id); }
std::size_t interpreter::node_count() const { return root_->count(); }

}  // namespace hls::net
