// Node construction for tracing: sharing of equal nodes, folding, balancing across stages.
#include "hls/builder.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "hls/net_eval.hpp"

namespace hls::net {

namespace {
thread_local int next_serial = 1;

// The values a node can take, as keys that order like the node's values: the bits for an
// unsigned node, the bits with the sign bit flipped for a signed one.
struct key_range {
  u128 lo, hi;
};
u128 order_key(u128 bits, int width, bool is_signed) {
  return is_signed ? (bits ^ (u128{1} << (width - 1))) & mask(width) : bits & mask(width);
}
key_range range_of(const module& m, std::uint32_t id) {
  const node& n = m.nodes[id];
  const u128 top = u128{1} << (n.width - 1);
  if (n.kind == op::constant) {
    const u128 k = order_key(n.value, n.width, n.is_signed);
    return {k, k};
  }
  if (n.kind == op::resize && n.in.size() == 1) {
    const node& x = m.nodes[n.in[0]];
    if (x.width < n.width) {
      const u128 span = mask(x.width);  // an extension holds the narrower value
      if (!x.is_signed) return n.is_signed ? key_range{top, top + span} : key_range{0, span};
      if (n.is_signed) return {top - (u128{1} << (x.width - 1)), top + (span >> 1)};
    }
  }
  return {0, mask(n.width)};
}

// A comparison whose result the operands' ranges decide (x < 0 unsigned, x <= its maximum,
// an extended value against a constant beyond the narrower value's range, x == x): 0 or 1,
// or -1 when the operands do not decide it. Verilator folds these too and warns (UNSIGNED,
// CMPCONST), which fails a -Wall lint; folded here, the Verilog has no constant comparison.
int known_comparison(const module& m, const node& n) {
  if (n.kind != op::eq && n.kind != op::ne && n.kind != op::lt && n.kind != op::le) return -1;
  if (n.in[0] == n.in[1]) return (n.kind == op::eq || n.kind == op::le) ? 1 : 0;
  const key_range a = range_of(m, n.in[0]), b = range_of(m, n.in[1]);
  switch (n.kind) {
    case op::lt:
      if (a.hi < b.lo) return 1;
      if (a.lo >= b.hi) return 0;
      break;
    case op::le:
      if (a.hi <= b.lo) return 1;
      if (a.lo > b.hi) return 0;
      break;
    case op::eq:
    case op::ne:
      if (a.hi < b.lo || b.hi < a.lo) return n.kind == op::ne ? 1 : 0;
      break;
    default: break;
  }
  return -1;
}
}  // namespace

builder::builder(module& m) : m_(m), serial_(next_serial++), outer_(innermost_) { innermost_ = this; }

builder::~builder() { innermost_ = outer_; }

builder& builder::current() {
  if (!innermost_) throw trace_error("hls: a traced value was used outside tracing (no active builder)");
  return *innermost_;
}

int builder::active_depth() { return innermost_ ? innermost_->depth() : 0; }

std::string builder::key_of(const node& n) const {
  std::string k = fmt::format("{}:{}:{}:{}:{}:{:x}:{:x}", static_cast<int>(n.kind), n.width, n.is_signed ? 1 : 0,
                              n.param, n.param2, static_cast<std::uint64_t>(n.value >> 64),
                              static_cast<std::uint64_t>(n.value));
  for (auto i : n.in) k += fmt::format(",{}", i);
  if (n.kind == op::constant && !n.name.empty()) k += "#" + n.name;  // a named constant is its own node
  return k;
}

std::uint32_t builder::intern(node n) {
  const std::string k = key_of(n);
  if (auto it = table_.find(k); it != table_.end()) return it->second;
  const auto id = static_cast<std::uint32_t>(m_.nodes.size());
  m_.nodes.push_back(std::move(n));
  table_.emplace(k, id);
  return id;
}

std::uint32_t builder::constant(int width, bool is_signed, u128 bits) { return named_constant(width, is_signed, bits, ""); }

std::uint32_t builder::named_constant(int width, bool is_signed, u128 bits, const std::string& name) {
  node n;
  n.kind = op::constant;
  n.width = static_cast<std::uint16_t>(width);
  n.is_signed = is_signed;
  n.value = bits & mask(width);
  n.name = name;
  return intern(std::move(n));
}

std::uint32_t builder::source(op kind, int width, bool is_signed, int param, int param2, std::string name) {
  node n;
  n.kind = kind;
  n.width = static_cast<std::uint16_t>(width);
  n.is_signed = is_signed;
  n.param = param;
  n.param2 = param2;
  n.name = std::move(name);
  if (pipe_.active) {
    n.pipeline = pipe_.id;
    n.stage = pipe_.stage;
  }
  const auto id = static_cast<std::uint32_t>(m_.nodes.size());
  m_.nodes.push_back(std::move(n));
  return id;
}

int builder::stage_of(std::uint32_t x) const {
  const node& n = m_.nodes[x];
  if (n.kind == op::constant) return -1;
  return (pipe_.active && n.pipeline == pipe_.id) ? n.stage : 0;
}

std::uint32_t builder::make(op kind, int width, bool is_signed, std::vector<std::uint32_t> in, int param) {
  if (width < 1 || width > max_width) throw trace_error(fmt::format("hls: node width {} out of range", width));
  for (auto i : in) {
    if (i >= m_.nodes.size()) throw trace_error("hls: operand from another module used in '" + m_.name + "'");
  }
  if (pipe_.active) {
    for (auto& i : in) {
      const int s = stage_of(i);
      if (s > pipe_.stage) {
        // Only after rewind_stage(): a lane read another lane's value of a later stage.
        throw trace_error(fmt::format("hls: a pipeline lane at stage {} read '{}' of stage {} (lanes must be independent)",
                                      pipe_.stage, m_.nodes[i].name.empty() ? std::string("a value") : m_.nodes[i].name, s));
      }
      if (s >= 0 && s < pipe_.stage) i = delay_to_stage(i, pipe_.stage);
    }
  }
  node n;
  n.kind = kind;
  n.width = static_cast<std::uint16_t>(width);
  n.is_signed = is_signed;
  n.param = param;
  n.in = std::move(in);

  const bool all_constant =
      !n.in.empty() && std::all_of(n.in.begin(), n.in.end(), [&](auto i) { return m_.nodes[i].kind == op::constant; });
  if (all_constant) {
    // Evaluate on a copy whose operands are renumbered 0..k-1, so folding costs O(k).
    std::vector<node> operands;
    std::vector<u128> values;
    node local = n;
    for (std::size_t i = 0; i < n.in.size(); ++i) {
      operands.push_back(m_.nodes[n.in[i]]);
      values.push_back(m_.nodes[n.in[i]].value);
      local.in[i] = static_cast<std::uint32_t>(i);
    }
    return constant(width, is_signed, evaluate(local, operands, values.data()));
  }
  if (auto s = simplify(n); s != none) return s;
  if (auto s = narrow_masked(n); s != none) return s;
  if (kind == op::mux && width == 1 && !is_signed && m_.nodes[n.in[1]].kind == op::constant &&
      m_.nodes[n.in[2]].kind == op::constant && m_.nodes[n.in[1]].value == 0 && m_.nodes[n.in[2]].value == 1) {
    return logic_not(n.in[0]);
  }
  if (pipe_.active) {
    n.pipeline = pipe_.id;
    n.stage = pipe_.stage;
  }
  return intern(std::move(n));
}

// Identities that keep the netlist small and readable; each returns an existing node, or a
// constant, of exactly the node's width and signedness.
std::uint32_t builder::simplify(const node& n) {
  auto is_const = [&](std::uint32_t i, u128 v) {
    const node& c = m_.nodes[i];
    return c.kind == op::constant && c.value == (v & mask(c.width));
  };
  // x and ~x (Verilator's bit-op-tree optimisation folds x & ~x, then warns on a comparison).
  auto complements = [&](std::uint32_t a, std::uint32_t b) {
    const node& x = m_.nodes[a];
    const node& y = m_.nodes[b];
    return (x.kind == op::bit_not && x.in[0] == b) || (y.kind == op::bit_not && y.in[0] == a);
  };
  auto same_type = [&](std::uint32_t i) {
    const node& x = m_.nodes[i];
    return x.width == n.width && x.is_signed == n.is_signed;
  };
  const u128 ones = mask(n.width);
  if (const int known = known_comparison(m_, n); known >= 0) return constant(1, false, static_cast<u128>(known));
  switch (n.kind) {
    case op::mux:
      if (m_.nodes[n.in[0]].kind == op::constant) return m_.nodes[n.in[0]].value ? n.in[1] : n.in[2];
      if (n.in[1] == n.in[2]) return n.in[1];
      if (n.width == 1 && !n.is_signed && is_const(n.in[1], 1) && is_const(n.in[2], 0)) return n.in[0];
      break;
    case op::bit_and:
      if (complements(n.in[0], n.in[1])) return constant(n.width, n.is_signed, 0);
      if (is_const(n.in[0], 0)) return n.in[0];
      if (is_const(n.in[1], 0)) return n.in[1];
      if (is_const(n.in[0], ones)) return n.in[1];
      if (is_const(n.in[1], ones)) return n.in[0];
      if (n.in[0] == n.in[1]) return n.in[0];
      break;
    case op::bit_or:
      if (complements(n.in[0], n.in[1])) return constant(n.width, n.is_signed, ones);
      if (is_const(n.in[0], 0)) return n.in[1];
      if (is_const(n.in[1], 0)) return n.in[0];
      if (is_const(n.in[0], ones)) return n.in[0];
      if (is_const(n.in[1], ones)) return n.in[1];
      if (n.in[0] == n.in[1]) return n.in[0];
      break;
    case op::bit_xor:
      if (is_const(n.in[0], 0)) return n.in[1];
      if (is_const(n.in[1], 0)) return n.in[0];
      if (n.in[0] == n.in[1]) return constant(n.width, n.is_signed, 0);
      if (complements(n.in[0], n.in[1])) return constant(n.width, n.is_signed, ones);
      break;
    case op::add:
      if (is_const(n.in[0], 0)) return n.in[1];
      if (is_const(n.in[1], 0)) return n.in[0];
      break;
    case op::sub:
      if (is_const(n.in[1], 0)) return n.in[0];
      if (n.in[0] == n.in[1]) return constant(n.width, n.is_signed, 0);
      break;
    case op::mul:
      if (is_const(n.in[0], 0)) return n.in[0];
      if (is_const(n.in[1], 0)) return n.in[1];
      if (is_const(n.in[0], 1)) return n.in[1];
      if (is_const(n.in[1], 1)) return n.in[0];
      break;
    case op::shl:
    case op::shr:
      if (n.param == 0) return n.in[0];
      // Every bit shifted out: 0, or the sign bits (an arithmetic shift by the width less one).
      // Verilator folds x << W to 0 too, and a comparison with it warns (UNSIGNED).
      if (n.param >= n.width) {
        if (n.kind == op::shr && n.is_signed) return n.width == 1 ? n.in[0] : make(op::shr, n.width, true, {n.in[0]}, n.width - 1);
        return constant(n.width, n.is_signed, 0);
      }
      break;
    case op::shl_var:
    case op::shr_var:
      // 0 shifted stays 0 (Verilator folds it, and warns on a comparison with it); a shift by 0.
      if (is_const(n.in[0], 0) || is_const(n.in[1], 0)) return n.in[0];
      break;
    case op::resize:
    case op::slice:
      if (n.param == 0 && same_type(n.in[0])) return n.in[0];
      break;
    default: break;
  }
  return none;
}

// Part of a value ANDed with a constant (a slice, or a truncating resize) is the AND of the
// parts: narrower, and the constant's part folds (to 0: a constant; to all ones: the part
// of the other operand). Verilator 5.006 also needs it: its bit-op-tree optimisation
// miscomputes bits and reductions of a masked value wider than 64 bits, e.g.
// `(|m[34:1]) | m[0]` with `m = r & 127'd1` (docs/verilog.md, "Verilator"), and gets the
// narrowed form right.
std::uint32_t builder::narrow_masked(const node& n) {
  if (n.kind != op::slice && n.kind != op::resize) return none;
  const node& a = m_.nodes[n.in[0]];
  if (a.kind != op::bit_and || n.width >= a.width) return none;
  int c = -1;
  if (m_.nodes[a.in[1]].kind == op::constant) c = 1;
  else if (m_.nodes[a.in[0]].kind == op::constant) c = 0;
  if (c < 0) return none;
  const std::uint32_t x = a.in[static_cast<std::size_t>(1 - c)];
  const int lo = n.kind == op::slice ? n.param : 0;
  const u128 bits = m_.nodes[a.in[static_cast<std::size_t>(c)]].value >> lo;
  const std::uint32_t part = make(n.kind, n.width, n.is_signed, {x}, n.kind == op::slice ? lo : 0);
  return make(op::bit_and, n.width, n.is_signed, {part, constant(n.width, n.is_signed, bits)});
}

std::uint32_t builder::resize(std::uint32_t x, int width, bool is_signed) {
  const node& n = m_.nodes[x];
  if (n.width == width && n.is_signed == is_signed) return x;
  // A resize of a widening resize is one resize of the first operand when the bits agree:
  // down to at least that operand's width, or further out from an extension that kept its
  // sign (an unsigned operand, or a signed one read signed).
  if (n.kind == op::resize && n.name.empty()) {
    const std::uint32_t inner = n.in[0];
    const node& in = m_.nodes[inner];
    if (n.width > in.width && width >= in.width && (width <= n.width || !in.is_signed || n.is_signed))
      return resize(inner, width, is_signed);
  }
  return make(op::resize, width, is_signed, {x});
}

std::uint32_t builder::mux(std::uint32_t sel, std::uint32_t a, std::uint32_t b, int width, bool is_signed) {
  return make(op::mux, width, is_signed, {sel, resize(a, width, is_signed), resize(b, width, is_signed)});
}

std::uint32_t builder::logic_and(std::uint32_t a, std::uint32_t b) { return make(op::bit_and, 1, false, {a, b}); }

std::uint32_t builder::logic_not(std::uint32_t a) { return make(op::bit_not, 1, false, {a}); }

std::uint32_t builder::condition_since(int depth) {
  std::uint32_t c = constant(1, false, 1);
  for (std::size_t i = static_cast<std::size_t>(depth); i < conditions_.size(); ++i) c = logic_and(c, conditions_[i]);
  return c;
}

void builder::begin_pipeline(int id, std::uint32_t enable) {
  if (pipe_.active) throw trace_error("hls: pipelines do not nest");
  pipe_ = pipeline_frame{};
  pipe_.active = true;
  pipe_.id = id;
  pipe_.enable = enable;
  pipe_.barrier = depth();
}

void builder::next_stage() {
  if (!pipe_.active) throw trace_error("hls: stage() outside a pipeline body");
  ++pipe_.stage;
}

void builder::rewind_stage(int stage) {
  if (!pipe_.active) throw trace_error("hls: rewind_stage() outside a pipeline body");
  if (stage < 0 || stage > pipe_.stage) throw trace_error(fmt::format("hls: cannot rewind a pipeline body from stage {} to {}", pipe_.stage, stage));
  pipe_.stage = stage;
}

int builder::end_pipeline() {
  const int stages = pipe_.stage;
  pipe_ = pipeline_frame{};
  return stages;
}

std::uint32_t builder::delay_to_stage(std::uint32_t x, int stage) {
  const int from = stage_of(x);
  if (from < 0 || from >= stage) return x;
  if (auto it = pipe_.delays.find({x, stage}); it != pipe_.delays.end()) return it->second;
  const std::uint32_t prev = delay_to_stage(x, stage - 1);
  const int width = m_.nodes[x].width;
  const bool is_signed = m_.nodes[x].is_signed;
  reg r;
  r.width = width;
  r.is_signed = is_signed;
  r.next = prev;
  r.enable = pipe_.enable;
  r.has_reset = false;
  r.stage = stage;
  r.delayed = x;
  const auto index = static_cast<int>(m_.regs.size());
  const int saved_stage = pipe_.stage;
  pipe_.stage = stage;
  const std::uint32_t q = source(op::reg, width, is_signed, index, 0, "");
  pipe_.stage = saved_stage;
  r.q = q;
  m_.regs.push_back(r);
  pipe_.delays.emplace(std::make_pair(x, stage), q);
  return q;
}

std::string builder::scoped(const std::string& name) const {
  std::string s;
  for (const auto& scope : scopes_) s += scope + "_";
  return s + name;
}

void builder::set_name(std::uint32_t id, const std::string& name) {
  node& n = m_.nodes[id];
  if (n.kind == op::constant || !n.name.empty()) return;  // constants print as literals; first name wins
  n.name = scoped(name);
}

void builder::note_fraction(std::uint32_t id, int frac) {
  node& n = m_.nodes[id];
  if (n.kind == op::constant) return;  // shared by every value with its bits; printed as literals
  if (n.frac == node::frac_none) n.frac = static_cast<std::int16_t>(frac);
  else if (n.frac != frac) n.frac = node::frac_mixed;
}

}  // namespace hls::net
