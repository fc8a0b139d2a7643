// The netlist that tracing records: nodes, ports, registers, memories and instances of a module.
//
// Invariants: a node's operands have smaller ids than the node; sources (constants,
// inputs, register outputs, memory read data, instance outputs) have no operands;
// operands of add/sub/mul/and/or/xor are already resized to the node's width and
// signedness, and operands of comparisons share one width and signedness.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hls/int_fwd.hpp"

namespace hls::net {

inline constexpr std::uint32_t none = 0xffffffffu;

enum class op : std::uint8_t {
  constant,
  input,
  reg,        // output of register `param`
  mem_rdata,  // read data of memory `param`
  inst_out,   // output port `param2` of instance `param`
  add,
  sub,
  mul,
  neg,
  bit_not,
  bit_and,
  bit_or,
  bit_xor,
  shl,      // by the constant `param`
  shr,      // by the constant `param`; arithmetic when the node is signed
  shl_var,  // by operand 1, unsigned
  shr_var,
  eq,
  ne,
  lt,
  le,
  mux,     // in[0] ? in[1] : in[2]
  slice,   // in[0][param + width - 1 : param]
  concat,  // in[0] is the most significant part
  resize,  // in[0] extended by its own signedness or truncated, then read with this node's signedness
  reduce_and,
  reduce_or,
  reduce_xor,
};

inline constexpr int op_count = static_cast<int>(op::reduce_xor) + 1;  // reduce_xor is the last

const char* op_name(op kind);
bool is_source(op kind);

struct node {
  op kind = op::constant;
  bool is_signed = false;
  std::uint16_t width = 1;
  std::int32_t param = 0;
  std::int32_t param2 = 0;
  std::vector<std::uint32_t> in;
  u128 value = 0;    // constants: the bits, masked to width
  std::string name;  // source-level name; empty for temporaries
  std::int32_t pipeline = -1;
  std::int32_t stage = 0;
  // Fraction bits of the fixed-point value this node is in the source (for the comments of
  // its declaration): frac_none for an integer, frac_mixed when the source reads it in more
  // than one format.
  std::int16_t frac = frac_none;
  static constexpr std::int16_t frac_none = INT16_MIN, frac_mixed = INT16_MIN + 1;
};

struct port {
  std::string name;
  int width = 1;
  bool is_signed = false;
  std::string format;  // e.g. "sfixed<18,3> S2.15"
  std::uint32_t node = none;  // inputs: the input node; outputs: the driver
};

struct reg {
  std::string name;
  int width = 1;
  bool is_signed = false;
  int frac = 0;  // fraction bits of its fixed-point type in the source (0: an integer)
  std::uint32_t q = none;
  std::uint32_t next = none;
  std::uint32_t enable = none;  // none: loads every cycle
  bool has_reset = true;
  u128 init = 0;
  // Pipeline registers: the stage they feed and the value they delay (for naming).
  int stage = -1;
  std::uint32_t delayed = none;
};

enum class memory_kind : std::uint8_t { block_ram, spram };
enum class read_during_write : std::uint8_t {
  read_first,   // a read of the address being written returns the old word
  write_first,  // ... returns the new word
  undefined,    // must not happen: checked in the value domain, emitted with (* no_rw_check *)
};

struct memory {
  std::string name;
  int width = 1;
  bool is_signed = false;
  int depth = 1;
  int addr_width = 1;
  memory_kind kind = memory_kind::block_ram;
  read_during_write rdw = read_during_write::read_first;
  std::uint32_t rdata = none;
  std::uint32_t raddr = none, ren = none, waddr = none, wdata = none, wen = none;
  std::vector<u128> init;  // empty: no initial contents
};

struct instance {
  std::string name;
  std::string module_name;
  std::vector<std::uint32_t> inputs;   // driver per input port of the child
  std::vector<std::uint32_t> outputs;  // inst_out node per output port of the child
};

struct pipeline_info {
  std::string name;
  int stages = 0;
};

struct module {
  std::string name;
  std::string purpose;     // one line
  std::string source;      // source file of the block
  std::string timing;      // latency and throughput, for the header comment
  std::vector<std::string> notes;
  std::vector<node> nodes;
  std::vector<port> inputs;
  std::vector<port> outputs;
  std::vector<reg> regs;
  std::vector<memory> memories;
  std::vector<instance> instances;
  std::vector<pipeline_info> pipelines;

  bool has_state() const { return !regs.empty() || !memories.empty() || !instances.empty(); }
};

// A top module and the modules it instantiates, children before parents.
struct design {
  std::vector<module> modules;
  const module& top() const { return modules.back(); }
  module& top() { return modules.back(); }
  const module* find(const std::string& name) const;
};

// An equality of a signal and a constant (state == IDLE, 5 == x): which operand is which;
// both none when node `id` is not one.
struct constant_equality {
  std::uint32_t subject = none;
  std::uint32_t constant = none;
};
constant_equality as_constant_equality(const std::vector<node>& nodes, std::uint32_t id);

// Nodes that something observable depends on (outputs, register and memory inputs, instance
// inputs): the emitter prints only these.
std::vector<bool> live_nodes(const module& m);

// Text form, one line per node, for tests and bug reports.
std::string to_text(const module& m);
std::string to_text(const design& d);

}  // namespace hls::net
