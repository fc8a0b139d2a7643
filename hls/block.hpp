// A block: the unit that is simulated cycle by cycle and emitted as one Verilog module.
//
// A block derives from hls::block<D>, declares its ports, registers, memories, pipelines and
// child instances as members (each registers itself with the block), and describes one
// clock cycle in behaviour(). The cycle model runs it with tick() (the cycle's combinational
// evaluation, for the block and every block below it) and then commit() (the clock edge);
// in the traced domain behaviour() runs once and records the netlist.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "hls/leaves.hpp"

namespace hls {

// Thrown by the value domain when a block breaks a documented rule (a memory
// read-during-write that is undefined, an address out of range).
struct rule_violation : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Type-erased access to one integer leaf, for harnesses and tracing.
class leaf_access {
 public:
  virtual ~leaf_access() = default;
  virtual int width() const = 0;
  virtual bool is_signed() const = 0;
  virtual void poke(u128 bits) = 0;       // value domain
  virtual u128 peek() const = 0;          // value domain
  virtual void set_node(std::uint32_t) = 0;  // traced domain
  virtual std::uint32_t node() const = 0;    // traced domain (materialises a lazy zero)
  virtual void clear() = 0;                  // zero (traced: the lazy zero, born at depth 0)
};

template <class N>
class leaf_ref final : public leaf_access {
 public:
  explicit leaf_ref(N& n) : n_(&n) {}
  int width() const override { return N::width; }
  bool is_signed() const override { return N::is_signed; }
  void poke(u128 bits) override {
    if constexpr (std::is_same_v<typename N::domain, value_domain>) *n_ = N::from_bits(bits);
    else throw std::logic_error("hls: poke on a traced leaf");
  }
  u128 peek() const override {
    if constexpr (std::is_same_v<typename N::domain, value_domain>) return n_->to_bits();
    else throw std::logic_error("hls: peek on a traced leaf");
  }
  void set_node(std::uint32_t id) override {
    if constexpr (std::is_same_v<typename N::domain, traced_domain>) {
      n_->set(id);
      n_->rebirth();
    } else {
      throw std::logic_error("hls: set_node on a value leaf");
    }
  }
  std::uint32_t node() const override {
    if constexpr (std::is_same_v<typename N::domain, traced_domain>) return n_->node();
    else throw std::logic_error("hls: node() on a value leaf");
  }
  void clear() override {
    if constexpr (std::is_same_v<typename N::domain, traced_domain>) {
      n_->reset_to_zero();
      n_->rebirth();
    } else {
      *n_ = N{};
    }
  }

 private:
  N* n_;
};

// Leaves of an object, with their name suffixes and formats.
struct leaf_entry {
  std::string suffix;
  std::string format;
  std::unique_ptr<leaf_access> access;
  int frac = 0;  // fraction bits of a fixed-point leaf
};

template <class T>
std::vector<leaf_entry> leaves_of(T& v) {
  std::vector<leaf_entry> out;
  for_each_leaf(v, [&](auto& leaf, const std::string& suffix, const std::string& format, int frac) {
    using N = std::remove_cvref_t<decltype(leaf)>;
    out.push_back({suffix, format, std::make_unique<leaf_ref<N>>(leaf), frac});
  });
  return out;
}

namespace net {
class builder;
struct design;
}  // namespace net

class block_base;

// A member of a block: a port, register, memory, pipeline or instance.
class member_base {
 public:
  virtual ~member_base() = default;
  // Value domain: the clock edge (reset: the cycle had rst high); whether the state that the
  // block's behaviour() reads changed (a register's value, a memory's words or read data, a
  // pipeline's contents, a child's state).
  virtual bool commit(bool /*reset*/) { return false; }
  // Value domain: back to the start of the cycle before another evaluation pass (outputs
  // zero, registers' next equal to their value, no memory access, no pipeline run). The
  // clock edge leaves every member so but the outputs, which keep the cycle's values until
  // the block next runs (a block that reruns nothing reuses them).
  virtual void begin_pass() {}
  // Value domain, output ports: zero, as the block's behaviour() starts a cycle.
  virtual void clear_output() {}
  // Value domain, a child's input ports, as the parent starts another pass: the input reads
  // zero until the parent assigns it again, and its value of the last pass is its guess.
  virtual void restart_input() {}
  // Value domain, input ports, as their block's behaviour() starts a pass: set what the
  // block sees (a child's input that its parent has not yet assigned, or assigned again
  // after the child ran in the last pass, shows a guess: in a cycle's first pass what the
  // child ran on last, in another pass the last pass's final value; a block run alone sees
  // its inputs as they are), and tell whether it is what the block saw when it last ran;
  // afterwards, put back what the parent wrote. input_unchanged(): whether the value now is
  // the one the block last ran on.
  virtual bool enter(bool /*first_pass*/, bool /*guess*/) { return true; }
  virtual void leave() {}
  virtual bool input_unchanged() const { return true; }
  // Value domain, output ports: keep the value now, and tell whether it is still the one kept
  // (a child run again alone must give its parent the outputs the parent already read).
  virtual void save_output() {}
  virtual bool output_as_saved() const { return true; }
  // Traced domain: create this member's nodes before behaviour(), record drivers after it.
  virtual void bind(net::builder&) {}
  virtual void record(net::builder&) {}
  // Instances: the child block, traced as a module of its own before its parent.
  virtual block_base* child() { return nullptr; }
  virtual const block_base* child() const { return nullptr; }
  virtual void set_child_module(const std::string&) {}
};

// Value domain: how a parent has assigned one of its child's inputs.
// The rule is here once, for both kinds of port (kept as bytes, or as members).
struct input_flags {
  bool assigned = false;     // whole, in this pass of the parent
  bool late = false;         // after the child ran in this pass
  bool late_before = false;  // after the child ran in the last pass

  void assign(bool child_ran) {
    assigned = true;
    late = late || child_ran;
  }
  // The parent starts another pass: nothing assigned yet, and this pass's lateness is the last's.
  void restart() { *this = {false, false, late}; }
  // Run inside the parent's pass, the child sees the guess for this input.
  bool shows_guess() const { return !assigned || late_before; }
};

// Value domain: a port whose type's bits are its bytes (no padding, and zero bytes are its
// T{}), which its block keeps as bytes: the cycle's work on such ports is copies and compares
// in one loop, not a virtual call per port and step (the other ports are members).
struct port_bytes {
  std::byte* value;
  std::byte* seen;      // an input: what the block last ran on, the guess for the next cycle;
                        // an output: its value when saved
  std::byte* guess;     // an input: its final value in the parent's last pass
  std::byte* written;   // an input: the parent's writes while the block runs on the guess
  input_flags* flags;   // an input
  std::size_t size;
  bool on_guess = false;
};

namespace detail {
// Port bytes come in 8-byte words (every value-domain number is one or two), and most ports
// are one word: a loop of word moves beats a library call.
inline bool same_bytes(const std::byte* a, const std::byte* b, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 8) {
    std::uint64_t x, y;
    std::memcpy(&x, a + i, 8);
    std::memcpy(&y, b + i, 8);
    if (x != y) return false;
  }
  return true;
}
inline void copy_bytes(std::byte* to, const std::byte* from, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 8) std::memcpy(to + i, from + i, 8);
}
inline void zero_bytes(std::byte* to, std::size_t n) {
  for (std::size_t i = 0; i < n; i += 8) std::memset(to + i, 0, 8);
}
}  // namespace detail

// One leaf of a port, as the harness and the emitter see it.
struct port_leaf {
  std::string name;
  std::string format;
  bool output = false;
  leaf_access* access = nullptr;
};

class block_base {
 public:
  block_base() = default;
  block_base(const block_base&) = delete;
  block_base& operator=(const block_base&) = delete;
  virtual ~block_base() = default;

  // The cycle model, value domain: one clock cycle's combinational evaluation of this block
  // and every block below it, from the inputs as set; read the outputs, then commit(). A
  // parent may read a child's outputs before it sets that child's inputs (valid/ready both
  // ways), so a hierarchy runs its behaviour() again, from the beginning of the cycle, until
  // every child saw in its behaviour() the inputs its parent finally gave it. Nothing takes
  // effect before commit(). A hierarchy that does not settle has a combinational loop.
  //
  // A block whose state did not change at the last clock edge and whose inputs are the ones
  // it last ran on would compute what it computed then (a behaviour is a function of the
  // state and the inputs): it is not run, and its outputs, next state and children stand.
  void tick() {
    for (int pass = 0; pass < max_passes; ++pass) {
      const bool first = fresh_;
      if (!first) begin_pass();
      run(first, false);
      if (skipped_ || !has_children_ || children_settled() || rerun_unsettled_children()) return;
    }
    throw std::logic_error("hls: block '" + module_name() + "' does not settle: a combinational loop through its instances");
  }
  static constexpr int max_passes = 16;
  // Passes of behaviour() that tick() has run (a hierarchy needs two when a parent sets a
  // child's inputs after the child's tick(); none when the block stands as it was).
  std::uint64_t passes() const { return passes_; }

  // Value domain: the clock edge for this block and its children (reset: rst was high);
  // whether any state changed.
  bool commit(bool reset = false) {
    bool changed = reset;
    if (!reset && skipped()) {
      // Nothing ran here this cycle: the state is as the last edge left it, and only the
      // inputs, which the parent may have given, and the children's, need their edge.
      for (auto* p : input_ports_) p->commit(false);
      for (auto* c : children_) c->commit(false);
    } else {
      for (auto* m : members_) changed = m->commit(reset) || changed;
      quiet_ = !changed;
    }
    if (is_child()) {
      // A child's inputs read zero until its parent assigns them in the next cycle.
      for (auto& p : input_bytes_) {
        *p.flags = {};
        detail::zero_bytes(p.value, p.size);
      }
      ran_in_pass_ = false;
    }
    fresh_ = true;
    skipped_ = false;  // after the members: a child's ports ask whether their parent was skipped
    return changed;
  }
  // Value domain: something outside the cycle changed this block's state (a harness wrote
  // a memory): it and the blocks above it run in the next cycle.
  void disturb() {
    for (block_base* b = this; b; b = b->parent_) b->quiet_ = false;
  }
  // Value domain: this cycle reuses the last cycle's results, the block's own or an
  // ancestor's (asked by members at commit()).
  bool skipped() const {
    for (const block_base* b = this; b; b = b->parent_) {
      if (b->skipped_) return true;
    }
    return false;
  }

  // Name of the emitted module (parameters included), and the lines of its header comment.
  virtual std::string module_name() const = 0;
  virtual std::string purpose() const { return {}; }
  // The header that defines the block, for the emitted file's header; a block emitted as a
  // child of another names its own (a listed block's is the registry's).
  virtual std::string source_header() const { return {}; }
  virtual std::string timing() const { return {}; }
  virtual std::vector<std::string> notes() const { return {}; }

  const std::vector<port_leaf>& inputs() const { return inputs_; }
  const std::vector<port_leaf>& outputs() const { return outputs_; }
  const std::vector<member_base*>& members() const { return members_; }
  bool is_child() const { return parent_ != nullptr; }
  // Value domain: whether this block has run in its parent's pass (a parent's assignment to
  // its input after that one comes late: the block ran on another value).
  bool ran_in_pass() const { return ran_in_pass_; }
  const std::string& instance_name() const { return instance_name_; }

  // Registration, called by the members' constructors.
  void add_member(member_base* m) { members_.push_back(m); }
  void add_child(member_base* instance) {
    has_children_ = true;
    children_.push_back(instance);
  }
  void add_port_leaf(port_leaf p) { (p.output ? outputs_ : inputs_).push_back(std::move(p)); }
  void add_input_port(member_base* port) { input_ports_.push_back(port); }
  void add_output_port(member_base* port) { output_ports_.push_back(port); }
  void add_port_bytes(const port_bytes& p, bool output) { (output ? output_bytes_ : input_bytes_).push_back(p); }
  void attach_to(block_base* parent, std::string name) {
    parent_ = parent;
    instance_name_ = std::move(name);
  }

 protected:
  // One clock cycle's behaviour: what the block's author writes. It is not an entry point:
  // the cycle model calls it through tick(), a parent through its instance, and tracing once.
  virtual void behaviour() = 0;

 private:
  template <class B>
  friend class instance;
  friend std::string trace_block(block_base&, net::design&);

  // Value domain: back to the start of the cycle (outputs zero, registers' next equal to
  // their value, no memory access, no pipeline run). The block's own inputs are its
  // parent's (restart_inputs()).
  void begin_pass() {
    // A child that has not run in this cycle (its parent reused its results in the first
    // pass) is at the start already, and its outputs must stand in case it reuses them.
    if (fresh_) return;
    for (auto& o : output_bytes_) detail::zero_bytes(o.value, o.size);
    for (auto* m : members_) m->begin_pass();
  }
  // Value domain, a child: its parent starts another pass. Each input reads zero until the
  // parent assigns it again (one assigned in a when() whose condition changed is not), and
  // its final value of the last pass is the guess.
  void restart_inputs() {
    for (auto& p : input_bytes_) {
      detail::copy_bytes(p.guess, p.value, p.size);
      detail::zero_bytes(p.value, p.size);
      p.flags->restart();
    }
    for (auto* p : input_ports_) p->restart_input();
    ran_in_pass_ = false;
  }
  // One pass: the inputs entered (and compared with the last run's), then behaviour(), or,
  // in a cycle's first pass with no state changed and the same inputs, nothing. Inside its
  // parent's pass (guess), a child runs on a guess for each input its parent has not
  // assigned yet, or assigned again after the child ran in the last pass; run alone, it
  // runs on its inputs as they are.
  void run(bool first, bool guess) {
    bool same = true, guessed = false;
    guess = guess && is_child();
    for (auto& p : input_bytes_) {
      p.on_guess = guess && p.flags->shows_guess();
      if (p.on_guess) {
        guessed = true;
        detail::copy_bytes(p.written, p.value, p.size);
        detail::copy_bytes(p.value, first ? p.seen : p.guess, p.size);
      }
      if (!detail::same_bytes(p.seen, p.value, p.size)) {
        same = false;
        detail::copy_bytes(p.seen, p.value, p.size);
      }
    }
    for (auto* p : input_ports_) same = p->enter(first, guess) && same;
    fresh_ = false;
    ran_in_pass_ = true;
    skipped_ = first && quiet_ && same;
    if (!skipped_) {
      if (first) {
        for (auto& o : output_bytes_) detail::zero_bytes(o.value, o.size);
        for (auto* o : output_ports_) o->clear_output();
      }
      ++passes_;
      behaviour();
    }
    if (guessed) {
      for (auto& p : input_bytes_) {
        if (p.on_guess) detail::copy_bytes(p.value, p.written, p.size);
        p.on_guess = false;
      }
    }
    for (auto* p : input_ports_) p->leave();
  }
  // One pass of this block inside its parent's. A child runs on a guess for each input its
  // parent has not assigned yet: in the cycle's first pass its value of the cycle before (a
  // parent usually wires its children after their tick(), and most inputs hold from cycle to
  // cycle), in another its final value of the last pass; the parent's own writes are put back
  // after it. When the parent's final inputs equal what the child ran on, the cycle settles
  // in one pass; otherwise the parent's tick() runs another.
  void run_as_child() { run(fresh_, true); }
  // Whether this block, and every block below it, ran on the inputs it has now: its results
  // in this cycle stand, and another pass of its parent need not run it again.
  bool saw_its_inputs() const {
    if (fresh_) return false;  // not run in this cycle: its first run decides (found by genfuzz)
    for (const auto& p : input_bytes_) {
      if (!detail::same_bytes(p.seen, p.value, p.size)) return false;
    }
    for (auto* p : input_ports_) {
      if (!p->input_unchanged()) return false;
    }
    return skipped_ || !has_children_ || children_settled();
  }
  // After a pass in which some children ran on inputs other than the final ones: run only
  // those again, on their final inputs. When each gives the outputs it gave before, this
  // block's pass read what another pass would read, and its results stand (most reruns are a
  // ready that changed after the child ran, which changes nothing the parent reads).
  bool rerun_unsettled_children() {
    for (auto* c : children_) {
      block_base& b = *c->child();
      if (b.saw_its_inputs()) continue;
      for (auto& o : b.output_bytes_) detail::copy_bytes(o.seen, o.value, o.size);
      for (auto* o : b.output_ports_) o->save_output();
      b.tick();
      for (const auto& o : b.output_bytes_) {
        if (!detail::same_bytes(o.seen, o.value, o.size)) return false;
      }
      for (auto* o : b.output_ports_) {
        if (!o->output_as_saved()) return false;
      }
    }
    return true;
  }
  // Whether every block below saw the inputs it has now (below a block that reused its
  // results, the children did too).
  bool children_settled() const {
    for (auto* c : children_) {
      if (!c->child()->saw_its_inputs()) return false;
    }
    return true;
  }

  std::vector<member_base*> members_;
  std::vector<member_base*> children_;
  std::vector<port_leaf> inputs_;
  std::vector<port_leaf> outputs_;
  std::vector<member_base*> input_ports_, output_ports_;  // value domain: the ports not kept as bytes
  std::vector<port_bytes> input_bytes_, output_bytes_;
  block_base* parent_ = nullptr;
  std::string instance_name_;
  bool has_children_ = false;
  bool fresh_ = true;     // no pass since construction or the last commit()
  bool quiet_ = false;    // the last commit() changed no state here or below
  bool skipped_ = false;  // this cycle reuses the last cycle's results
  bool ran_in_pass_ = false;  // a child: has run in its parent's pass
  std::uint64_t passes_ = 0;
};

template <class D>
class block : public block_base {
  static_assert(is_domain<D>, "hls::block<D>: D must be hls::value_domain or hls::traced_domain");

 public:
  using domain = D;
};

}  // namespace hls

// Inside a block template over domain D: short names for the types of that domain.
#define HLS_BLOCK_TYPES(D)                                 \
  template <int W_>                                        \
  using uint = ::hls::uint<W_, D>;                         \
  template <int W_>                                        \
  using sint = ::hls::sint<W_, D>;                         \
  template <int W_, int I_>                                \
  using ufixed = ::hls::ufixed<W_, I_, D>;                 \
  template <int W_, int I_>                                \
  using sfixed = ::hls::sfixed<W_, I_, D>;                 \
  using bit = ::hls::uint<1, D>
