// Random blocks for fuzzing the generator: a graph description, its generation from a seed,
// its C++ source, its JSON form, and the mutations that shrink it.
//
// A design is a list of block templates (children before parents, the top last). A block
// has members (ports, streams, registers, memories, pipelines, instances), objects (every
// leaf that can be read or assigned, e.g. "s0.valid" of a stream or "c1->x" of a child) and
// a behaviour: statements over values in SSA form. Every value has an exact hls type, worked
// out here with the rules of docs/hls.md; the written source checks each one with a
// static_assert, so a disagreement between this model and the library fails to compile.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace genfuzz {

using u128 = unsigned __int128;

// An integer (int_t<w, s>) or a fixed-point number (fixed_t<w, i, s>).
struct ty {
  bool fixed = false;
  int w = 1;
  int i = 0;
  bool s = false;
  int frac() const { return fixed ? w - i : 0; }
  bool is_bit() const { return !fixed && w == 1 && !s; }
  bool operator==(const ty&) const = default;
};

enum class op : std::uint8_t {
  read,  // an object (obj, elem; p0: 0 value, 1 a register's next, 2 a memory's q())
  zero,  // T{} (the shrinker's stand-in for a removed value)
  add, sub, mul, band, bor, bxor,
  neg, bnot,
  shl_c, shr_c,  // by p0; p1: 0 a native int, 1 a constant N_c
  shl_v, shr_v,
  eq, ne, lt, le, gt, ge,
  select,
  slice,   // bits<p0, p1>
  bit,     // bit<p0>
  index,   // x[p0]
  cat,
  rand_, ror, rxor,
  as_signed, as_unsigned,
  wrap, saturate,
  resize,    // to target, quant q, overflow ov
  to_fixed,  // fixed<w, target.i, s>::from_raw_int(x)
  raw,       // x.raw_int()
  fadd, fsub, fmul, fneg,
  fselect,
  fcmp,      // p0: relation 0..5 as eq ne lt le gt ge
  fshl, fshr,
  land, lor, lnot,
  bit_at,
  count_,
};
const char* op_text(op o);

// An operand: a value, or an inline constant.
struct operand {
  int v = -1;     // value id; -1: a constant
  int form = 0;   // constants: 0 N_c / -N_c, 1 uint<W>(N) of the block's domain, 2 hls::uint<W>::from_bits(...)
  long long lit = 0;  // form 0 and 1
  ty t;               // forms 1 and 2 (form 0: implied by lit)
  u128 bits = 0;      // form 2
  bool is_const() const { return v < 0; }
};

enum class sk : std::uint8_t {
  def,         // const auto v<id> = <op>(a...)
  local,       // T l<obj> = src (or T{})
  assign,      // <obj>[elem] = convert(src)
  when,        // when(conds[0], bodies[0]).elsewhen(...)...otherwise(bodies.back() when conds.back() < 0)
  ram_read,    // m.read(args[0])
  ram_write,   // m.write(args[0], args[1..])
  ram_access,  // m.access(args[0], args[1], args[2], args[3..])
  pipeline,    // auto pr = p.run(args[0], args[1], body); results ids[0] valid, ids[1] ready, ids[2..] data
  stage,       // pp.stage() inside a pipeline body
  tick,        // c.tick()
  scope,       // hls::scope (until the end of the enclosing body)
};

struct stmt {
  sk kind = sk::def;
  int id = -1;  // def, local: the value id defined
  op o = op::zero;
  std::vector<operand> a;
  long long p0 = 0, p1 = 0;
  ty target;
  int q = 0, ov = 0;  // quantisation and overflow of resize, and of an assignment that narrows
  std::string name;   // hls::name of a def; the scope's text
  int obj = -1, elem = -1;
  operand src;
  bool has_src = false;
  std::vector<int> conds;  // when: -1 marks otherwise
  std::vector<std::vector<stmt>> bodies;  // when branches; a pipeline body is bodies[0]
  int form = 0;            // when: 1 writes the three-argument when(c, then, otherwise)
  std::vector<int> ids;    // pipeline results
  std::vector<operand> args;
  std::vector<int> rets;   // pipeline: values the body returns
};

enum class ok : std::uint8_t {
  in, out,      // a plain port (or a stream's leaf: parent >= 0)
  stream_in, stream_out,  // a stream member (its leaves are separate objects)
  reg, local, ram, pipeline, child,
  child_in, child_out,  // a child's port, seen from the parent
};

struct object {
  ok kind = ok::in;
  std::string cxx;    // C++ spelling ("i0", "s1.valid", "c0->s2.ready", "l3", "r1", "m0", "p0", "c0")
  std::string hname;  // the hls name given at declaration
  ty t;
  int count = 0;      // std::array<T, count> when > 0
  std::vector<u128> init;  // register init per element; memory contents (word-major) when non-empty
  int depth = 0, ram_kind = 0, rule = 0;  // memories: kind 0 block RAM, 1 SPRAM; rule 0 rf, 1 wf, 2 undefined
  int stages = 0;     // pipelines
  int block = -1;     // child: the child's block index
  int parent = -1;    // stream leaves: the stream object; child ports: the child object
  int leaf = -1;      // child ports: the port object's index in the child block
  int role = 0;       // stream leaves: 1 valid, 2 data, 3 ready
  bool alive = true;
};

struct block {
  std::string tmpl;         // C++ template name
  std::string module_name;  // hls module name
  std::vector<object> objects;  // members in declaration order, then locals and child ports
  std::vector<ty> values;       // type of each value id
  std::vector<stmt> body;
  bool alive = true;
};

struct design {
  std::uint64_t seed = 0;
  std::vector<block> blocks;  // children first; the top is the last live one
  std::string features;       // what the generator was allowed to use (for the reproducer's header)
  int top() const;
};

// What the generator may use; the long run can leave out a feature that hits a known bug.
struct options {
  int size = 3;        // statements scale (1 small .. 6 large)
  int max_depth = 2;   // levels of children below the top
  std::set<std::string> avoid;  // feature tags, see feature_tags()
};
const std::vector<std::string>& feature_tags();

design generate(std::uint64_t seed, const options& o);

// The C++ source: the templates in namespace `ns`, and the registration of the top as `entry`.
std::string write_source(const design& d, const std::string& ns, const std::string& entry);

nlohmann::json to_json(const design& d);
design from_json(const nlohmann::json& j);

// Recomputes every value's type from the declared types; false when an operator's
// operands no longer fit it (a narrowed width under a slice, a result over 128 bits).
bool retype(design& d);

// Removes definitions and statements that nothing observable depends on.
void remove_dead_code(design& d);

// One shrinking step: candidate k of the design (fewer or narrower parts), or nullopt when k
// is past the last. Candidates come roughly largest reduction first.
std::optional<design> shrink_candidate(const design& d, std::size_t k, const std::string& failing_port);

// A measure of size (statements and bits), to report how much shrinking gained.
std::size_t size_of(const design& d);
std::string describe(const design& d);

}  // namespace genfuzz
