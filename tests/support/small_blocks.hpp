// Small blocks, one construct each, for the block tests and the golden Verilog tests.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::test {

using namespace hls::literals;

// A register and when/elsewhen/otherwise: a saturating up/down counter.
template <class D>
struct counter : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<bit> up{this, "up"};
  hls::in<bit> down{this, "down"};
  hls::out<uint<4>> value{this, "value"};
  hls::out<bit> at_limit{this, "at_limit"};
  hls::reg<uint<4>> count{this, "count", 5_c};
  std::string module_name() const override { return "counter"; }
  std::string purpose() const override { return "saturating up/down counter"; }
 protected:
  void behaviour() override {
    hls::when(up & (count != 15_c), [&] { count.next = hls::wrap<uint<4>>(count + 1_c); })
        .elsewhen(down & (count != 0_c), [&] { count.next = hls::wrap<uint<4>>(count - 1_c); });
    value = count;
    hls::when(count == 15_c, [&] { at_limit = 1_c; }).elsewhen(count == 0_c, [&] { at_limit = 1_c; });
  }
};

// A plain local variable assigned in branches (a multiplexer in hardware), and names.
template <class D>
struct chooser : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<2>> sel{this, "sel"};
  hls::in<sint<8>> a{this, "a"};
  hls::in<sint<8>> b{this, "b"};
  hls::out<sint<10>> y{this, "y"};
  std::string module_name() const override { return "chooser"; }
 protected:
  void behaviour() override {
    hls::scope s{"pick"};
    sint<10> choice = a;
    hls::when(sel == 1_c, [&] { choice = b; })
        .elsewhen(sel == 2_c, [&] { choice = hls::name(a + b, "sum"); })
        .elsewhen(sel == 3_c, [&] {
          choice = -a;
          hls::when(a == -128_c, [&] { choice = 0_c; });  // nested: the last assignment wins
        });
    y = choice;
  }
};

// A two-stage pipeline where one operand crosses both stages.
template <class D>
struct scaler : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<12>> out{this, "out"};
  hls::in<uint<4>> gain{this, "gain"};
  hls::pipeline<D> pipe{this, "scale", 2};
  std::string module_name() const override { return "scaler"; }
  std::string timing() const override { return "latency 2, one item per cycle"; }
 protected:
  void behaviour() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) {
      auto scaled = hls::name(in.data * gain, "scaled");
      p.stage();
      auto shifted = hls::name(scaled >> 1, "halved");
      p.stage();
      return hls::wrap<uint<12>>(shifted + in.data);  // in.data is delayed two stages
    });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
  }
};

// Both RAM templates: a block RAM (read-first) and a single-port SPRAM.
template <class D>
struct memories : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> addr{this, "addr"};
  hls::in<uint<8>> data{this, "data"};
  hls::in<bit> write{this, "write"};
  hls::out<uint<8>> from_bram{this, "from_bram"};
  hls::out<uint<8>> from_spram{this, "from_spram"};
  hls::ram<uint<8>, 16> bram{this, "bram"};
  hls::ram<uint<8>, 16> spram{this, "spram", hls::memory_kind::spram};
  std::string module_name() const override { return "memories"; }
 protected:
  void behaviour() override {
    bram.read(addr);
    hls::when(write, [&] {
      bram.write(hls::wrap<uint<4>>(addr + 1_c), data);
      spram.write(addr, data);
    }).otherwise([&] { spram.read(addr); });
    from_bram = bram.q();
    from_spram = spram.q();
  }
};

// A parent with two identical children (one module definition, two instances).
template <class D>
struct counter_pair : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<bit> up{this, "up"};
  hls::out<uint<5>> total{this, "total"};
  hls::instance<counter<D>> left{this, "left"};
  hls::instance<counter<D>> right{this, "right"};
  std::string module_name() const override { return "counter_pair"; }
 protected:
  void behaviour() override {
    left->up = up;
    left.tick();
    right->down = up;  // right->up stays undriven: zero
    right.tick();
    total = left->value + right->value;
  }
};

// A register slice: one item held between a valid/ready input and output (ready when empty
// or when the held item leaves).
template <class D>
struct register_slice : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<8>> out{this, "out"};
  hls::reg<bit> full{this, "full", 0_c};
  hls::reg<uint<8>> item{this, "item", 0_c};
  std::string module_name() const override { return "register_slice"; }
 protected:
  void behaviour() override {
    out.valid = full;
    out.data = item;
    in.ready = !full | out.ready;
    hls::when(in.fire(), [&] {
      item.next = in.data;
      full.next = 1_c;
    }).elsewhen(out.fire(), [&] { full.next = 0_c; });
  }
};

// Two register slices in a row, ticked before they are wired: the first child's ready comes
// from the second's, which the parent sets after both ticks.
template <class D>
struct two_slices : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<8>> out{this, "out"};
  hls::instance<register_slice<D>> first{this, "first"};
  hls::instance<register_slice<D>> second{this, "second"};
  std::string module_name() const override { return "two_slices"; }
 protected:
  void behaviour() override {
    first.tick();
    second.tick();
    first->in.valid = in.valid;
    first->in.data = in.data;
    in.ready = first->in.ready;
    second->in.valid = first->out.valid;
    second->in.data = first->out.data;
    first->out.ready = second->in.ready;
    out.valid = second->out.valid;
    out.data = second->out.data;
    second->out.ready = out.ready;
  }
};

// A three-stage pipeline: y = ((x * 3) + 1) ^ x.
template <class D>
struct three_stages : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<8>> out{this, "out"};
  hls::pipeline<D> pipe{this, "steps", 3};
  std::string module_name() const override { return "three_stages"; }
 protected:
  void behaviour() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) {
      auto tripled = hls::name(in.data * 3_c, "tripled");
      p.stage();
      auto plus_one = hls::name(tripled + 1_c, "plus_one");
      p.stage();
      auto mixed = hls::name(hls::wrap<uint<8>>(plus_one) ^ in.data, "mixed");
      p.stage();
      return mixed;
    });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
  }
};

// Two three-stage pipelines chained as children, the downstream one ticked first: its
// inputs come from the upstream one, whose ready comes from it.
template <class D>
struct chained_pipelines : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<8>> out{this, "out"};
  hls::instance<three_stages<D>> upstream{this, "upstream"};
  hls::instance<three_stages<D>> downstream{this, "downstream"};
  std::string module_name() const override { return "chained_pipelines"; }
 protected:
  void behaviour() override {
    downstream.tick();
    downstream->out.ready = out.ready;
    out.valid = downstream->out.valid;
    out.data = downstream->out.data;
    upstream->in.valid = in.valid;
    upstream->in.data = in.data;
    upstream->out.ready = downstream->in.ready;
    upstream.tick();
    in.ready = upstream->in.ready;
    downstream->in.valid = upstream->out.valid;
    downstream->in.data = upstream->out.data;
  }
};

// Two pipelines of one block, the second's body reading the first's registered result
// after a stage: that result must be sampled at the second's entry and delayed with it
// (each pipeline of a module has its own id in the tracer; found by genfuzz).
template <class D>
struct pipelines_in_a_row : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<8>> out{this, "out"};
  hls::pipeline<D> first{this, "first", 1};
  hls::pipeline<D> second{this, "second", 2};
  std::string module_name() const override { return "pipelines_in_a_row"; }
 protected:
  void behaviour() override {
    auto a = first.run(in.valid, out.ready, [&](auto& p) {
      auto x = hls::wrap<uint<8>>(in.data + 1_c);
      p.stage();
      return x;
    });
    auto b = second.run(a.valid, out.ready, [&](auto& p) {
      p.stage();
      auto y = hls::wrap<uint<8>>(a.data + in.data);  // both sampled at the second's entry
      p.stage();
      return y;
    });
    in.ready = a.ready;
    out.valid = b.valid;
    out.data = b.data;
  }
};

// A parent that reuses its results in a cycle's first pass and then gets a new input after
// its tick(), so it runs again; its child, which had not run in that cycle, must keep the
// outputs it reuses (found by genfuzz: they read zero). The child's input is set after its
// tick() too, to a constant, so the child always reuses its results.
template <class D>
struct echo : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> a{this, "a"};
  hls::out<uint<4>> y{this, "y"};
  std::string module_name() const override { return "echo"; }
 protected:
  void behaviour() override { y = a; }
};
template <class D>
struct echo_parent : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<8>> x{this, "x"};
  hls::out<uint<4>> y{this, "y"};
  hls::instance<echo<D>> e{this, "e"};
  std::string module_name() const override { return "echo_parent"; }
 protected:
  void behaviour() override {
    e.tick();
    y = e->y;
    e->a = uint<4>(5_c);
  }
};
template <class D>
struct rerun_parent : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<8>> in{this, "in_data"};
  hls::out<uint<4>> y{this, "y"};
  hls::instance<echo_parent<D>> p{this, "p"};
  std::string module_name() const override { return "rerun_parent"; }
 protected:
  void behaviour() override {
    p.tick();
    y = p->y;
    p->x = in;
  }
};

// A child's input assigned both before and after the child's tick() (the last assignment
// counts), and one assigned in a when() whose condition comes from another child's output,
// which changes between the parent's passes (found by genfuzz: the first did not settle, the
// second kept the first pass's value).
template <class D>
struct late_inputs : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<8>> in{this, "in_data"};
  hls::out<uint<4>> y{this, "y"};
  hls::out<uint<4>> z{this, "z"};
  hls::instance<echo<D>> twice{this, "twice"};
  hls::instance<echo<D>> first{this, "first"};
  hls::instance<echo<D>> guarded{this, "guarded"};
  std::string module_name() const override { return "late_inputs"; }
 protected:
  void behaviour() override {
    twice->a = uint<4>(3_c);
    twice.tick();
    y = twice->y;
    first.tick();
    hls::when(first->y > 7_c, [&] { guarded->a = hls::wrap<uint<4>>(in); });
    guarded.tick();
    z = guarded->y;
    twice->a = hls::wrap<uint<4>>(in);
    first->a = hls::wrap<uint<4>>(in >> 4_c);
  }
};

// Prefix operators on prefix operators, each used once, so that the emitter prints them in
// place: |(|x), ^(~x) (not ^~x, the XNOR reduction), ~(&x) (found by genfuzz: ||x); a negated
// negation keeps its wires (each negation widens its operand first).
template <class D>
struct prefix_chains : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<6>> x{this, "x"};
  hls::out<bit> any{this, "any"};
  hls::out<bit> parity_of_not{this, "parity_of_not"};
  hls::out<bit> not_all{this, "not_all"};
  hls::out<sint<9>> minus_minus{this, "minus_minus"};
  std::string module_name() const override { return "prefix_chains"; }
 protected:
  void behaviour() override {
    any = hls::or_reduce(hls::or_reduce(x ^ uint<6>(5_c)));
    parity_of_not = hls::xor_reduce(~x);
    not_all = ~hls::and_reduce(x | uint<6>(9_c));
    minus_minus = -(-x);
  }
};

// Names that are keywords somewhere: SystemVerilog (bins, ref, final), C++ (switch, double,
// operator), Verilator's reserved words (vector), names that meet after escaping (reg and
// reg_, a.b and a_b), a double underscore, and a child module with a keyword for a name. Found
// by genfuzz: members of the Verilated model class (eval, contextp, name, traceConfig), the
// emitter's lint sink _unused, the module's own name, a child instance named like a port of
// its module (spare), a memory that is never written and one that is never read.
template <class D>
struct keyword_child : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> ref{this, "ref"};
  hls::out<uint<4>> final_{this, "final"};
  hls::out<uint<4>> spare{this, "spare"};
  std::string module_name() const override { return "interface"; }
 protected:
  void behaviour() override {
    final_ = hls::wrap<uint<4>>(ref + 1_c);
    spare = ref ^ uint<4>(5_c);
  }
};

template <class D>
struct keyword_names : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> ref{this, "ref"};
  hls::in<uint<4>> switch_port{this, "switch"};
  hls::in<bit> double_port{this, "double"};
  hls::in<uint<3>> reg_port{this, "reg"};
  hls::in<uint<3>> reg_underscore{this, "reg_"};
  hls::out<uint<4>> operator_port{this, "operator"};
  hls::out<uint<4>> vector_port{this, "vector"};
  hls::out<uint<3>> dotted{this, "a.b"};
  hls::out<uint<3>> underscored{this, "a_b"};
  hls::out<uint<4>> doubled{this, "two__underscores"};
  hls::in<uint<2>> eval_port{this, "eval"};
  hls::in<uint<2>> contextp_port{this, "contextp"};
  hls::out<uint<2>> name_port{this, "name"};
  hls::out<uint<2>> trace_config_port{this, "traceConfig"};
  hls::in<uint<2>> unused_port{this, "_unused"};
  hls::out<uint<2>> own_name_port{this, "keyword_names"};
  hls::reg<uint<4>> final_reg{this, "final", 0_c};
  hls::reg<uint<4>> logic_reg{this, "logic", 0_c};
  hls::ram<uint<4>, 8> bins{this, "bins"};
  hls::ram<uint<4>, 8> never_written{this, "never_written"};  // reads 0 (found by genfuzz: undriven)
  hls::ram<uint<4>, 8> never_read{this, "never_read"};  // written only (found by genfuzz: unused)
  hls::out<uint<4>> zeros{this, "zeros"};
  hls::instance<keyword_child<D>> child{this, "module"};
  hls::instance<keyword_child<D>> second_child{this, "spare"};
  std::string module_name() const override { return "keyword_names"; }
 protected:
  void behaviour() override {
    child->ref = ref;
    child.tick();
    bins.read(hls::wrap<uint<3>>(ref));
    hls::when(double_port, [&] { bins.write(hls::wrap<uint<3>>(switch_port), ref); });
    final_reg.next = hls::name(hls::wrap<uint<4>>(final_reg + switch_port), "static");
    logic_reg.next = child->final_;
    operator_port = bins.q() ^ final_reg;
    vector_port = logic_reg;
    dotted = reg_port;
    underscored = reg_underscore;
    doubled = hls::name(ref & switch_port, "int");
    name_port = eval_port ^ contextp_port;
    trace_config_port = eval_port & contextp_port;
    second_child->ref = ref;
    second_child.tick();
    own_name_port = unused_port ^ hls::wrap<uint<2>>(second_child->final_ ^ second_child->spare ^ child->spare);
    never_written.read(hls::wrap<uint<3>>(switch_port));
    zeros = never_written.q();
    hls::when(double_port, [&] { never_read.write(hls::wrap<uint<3>>(reg_port), switch_port); });
  }
};

}  // namespace tailor::test
