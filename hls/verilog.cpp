// Verilog emission: names from the source, explicit widths and extension, one continuous
// assignment per operator, clocked always blocks for registers and memories.
#include "hls/verilog.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "hls/fixed.hpp"
#include "hls/net_eval.hpp"
#include "hls/verilog_lint_sink.hpp"
#include "hls/verilog_naming.hpp"
#include "hls/verilog_names.hpp"

namespace hls::net {

namespace {

std::string range_text(int width) { return width == 1 ? "" : fmt::format("[{}:0]", width - 1); }

// Negative values of signed nodes print as negative numbers; everything else as its bits.
std::string literal(int width, u128 bits, bool is_signed = false) {
  bits &= mask(width);
  if (is_signed && width > 1 && (bits >> (width - 1)) & 1) {
    const u128 magnitude = (~bits + 1) & mask(width);
    if (magnitude <= 1024) {
      return fmt::format("-{}'sd{}", width, static_cast<unsigned>(magnitude));
    }
  }
  if (bits < 1024) return fmt::format("{}'d{}", width, static_cast<unsigned>(bits));
  const auto hi = static_cast<std::uint64_t>(bits >> 64);
  const auto lo = static_cast<std::uint64_t>(bits);
  return hi ? fmt::format("{}'h{:x}{:016x}", width, hi, lo) : fmt::format("{}'h{:x}", width, lo);
}

const char* binary_symbol(op kind) {
  switch (kind) {
    case op::add: return "+";
    case op::sub: return "-";
    case op::mul: return "*";
    case op::bit_and: return "&";
    case op::bit_or: return "|";
    case op::bit_xor: return "^";
    case op::eq: return "==";
    case op::ne: return "!=";
    case op::lt: return "<";
    case op::le: return "<=";
    default: return nullptr;
  }
}

class module_emitter {
 public:
  // names_of: the signal names of each module emitted before this one (its children).
  module_emitter(const design& d, const module& m, const emit_options& o,
                 const std::map<std::string, std::set<std::string>>& names_of)
      : d_(d), m_(m), opt_(o), names_of_(names_of), ports_(verilog_port_names(m)) {}

  const std::vector<std::string>& warnings() const { return warnings_; }
  // Every signal name of the module (after run()).
  const std::set<std::string>& names() const { return claims_.taken(); }

  std::string run() {
    analyse();
    name_signals();
    std::string body = render_body();
    return header() + "`default_nettype none\n\n" + module_head() + body + "endmodule\n\n`default_nettype wire\n";
  }

 private:
  // ---- analysis ----

  void analyse() {
    const std::size_t n = m_.nodes.size();
    reachable_ = live_nodes(m_);
    // Sources are printed as declarations whether or not anything reads them.
    for (const auto& p : m_.inputs) reachable_[p.node] = true;
    for (const auto& r : m_.regs) reachable_[r.q] = true;
    for (const auto& mem : m_.memories) reachable_[mem.rdata] = true;
    for (const auto& inst : m_.instances)
      for (auto id : inst.outputs) reachable_[id] = true;
    users_.assign(n, {});
    for (std::size_t id = 0; id < n; ++id) {
      if (!reachable_[id]) continue;
      for (auto operand : m_.nodes[id].in) users_[operand].push_back(static_cast<std::uint32_t>(id));
    }
  }

  bool is_wire_backed(std::uint32_t id) const { return !name_[id].empty(); }

  bool used_as_register_input(std::uint32_t id) const {
    for (const auto& r : m_.regs)
      if (r.next == id || r.enable == id) return true;
    for (const auto& mem : m_.memories)
      for (auto x : {mem.raddr, mem.ren, mem.waddr, mem.wdata, mem.wen})
        if (x == id) return true;
    for (const auto& inst : m_.instances)
      for (auto x : inst.inputs)
        if (x == id) return true;
    return false;
  }

  // A part of a declared signal (or a localparam) that starts at bit lo.
  struct bit_range {
    std::uint32_t signal = none;
    int lo = 0;
  };
  // A signal, or a slice or narrowing resize of one (through any number of them): a part
  // select of a name, which Verilog can print; anything else is an expression.
  std::optional<bit_range> part_of_signal(std::uint32_t id) const {
    const node& nd = m_.nodes[id];
    if (is_wire_backed(id)) return bit_range{id, 0};
    if (!nd.name.empty() || inline_depth_.size() <= id || inline_depth_[id] > 0) return std::nullopt;
    const bool narrowing = nd.kind == op::slice || (nd.kind == op::resize && nd.width <= m_.nodes[nd.in[0]].width);
    if (!narrowing) return std::nullopt;
    auto inner = part_of_signal(nd.in[0]);
    if (inner && nd.kind == op::slice) inner->lo += nd.param;
    return inner;
  }

  // Unnamed resizes and slices of a part of a signal print inline; everything else gets a
  // wire. A widening one is an expression ({fill, x}), which a slice or resize cannot read.
  bool inlinable(std::uint32_t id) const {
    const node& nd = m_.nodes[id];
    if (nd.kind == op::constant) return true;
    if (nd.kind != op::resize && nd.kind != op::slice) return false;
    if (!nd.name.empty() || !part_of_signal(nd.in[0])) return false;
    const bool widening = nd.kind == op::resize && nd.width > m_.nodes[nd.in[0]].width;
    if (!widening) return true;
    for (auto u : users_[id]) {
      const op k = m_.nodes[u].kind;
      if (k == op::resize || k == op::slice) return false;
    }
    return true;
  }

  // A slice or resize of a part of a signal, as a part select (and an extension).
  std::string part_text(std::uint32_t id) {
    const node& nd = m_.nodes[id];
    const node& xn = m_.nodes[nd.in[0]];
    const bit_range x = *part_of_signal(nd.in[0]);
    const std::string& sig = name_[x.signal];
    const int sw = m_.nodes[x.signal].width;
    if (nd.kind == op::slice) return part(sig, sw, x.lo + nd.param + nd.width - 1, x.lo + nd.param);
    if (nd.width <= xn.width) return part(sig, sw, x.lo + nd.width - 1, x.lo);
    const std::string xs = part(sig, sw, x.lo + xn.width - 1, x.lo);
    const int k = nd.width - xn.width;
    const std::string fill = xn.is_signed ? part(sig, sw, x.lo + xn.width - 1, x.lo + xn.width - 1) : std::string("1'b0");
    if (k == 1) return fmt::format("{{{}, {}}}", fill, xs);
    return fmt::format("{{{{{}{{{}}}}}, {}}}", k, fill, xs);
  }

  // Whether `user` evaluates its operand `id` at exactly that operand's width, so the operand
  // can print inside it: Verilog sizes an operator by its context, and an operand printed in
  // place must compute what its own wire would hold. Concatenations, reductions, a mux's
  // condition and a shift's amount read their operand self-determined; the operators whose
  // operands are all one width, at that width; comparisons, at their operands' common width.
  bool reads_at_own_width(const node& user, std::uint32_t id) const {
    const int w = m_.nodes[id].width;
    auto operands_are = [&](std::size_t from) {
      for (std::size_t i = from; i < user.in.size(); ++i)
        if (m_.nodes[user.in[i]].width != w) return false;
      return true;
    };
    switch (user.kind) {
      case op::concat:
      case op::reduce_and:
      case op::reduce_or:
      case op::reduce_xor: return true;
      case op::mux: return user.in[0] == id || (user.width == w && operands_are(1));
      case op::shl_var:
      case op::shr_var: return user.in[1] == id || user.width == w;
      case op::shl:
      case op::shr:
      case op::bit_not:
      case op::neg: return user.width == w;
      case op::add:
      case op::sub:
      case op::bit_and:
      case op::bit_or:
      case op::bit_xor: return user.width == w && operands_are(0);
      case op::eq:
      case op::ne:
      case op::lt:
      case op::le: return operands_are(0);
      default: return false;  // a product prints its operands at their natural widths; a slice needs a signal
    }
  }

  // An unnamed operator that one other operator reads (or ~x of a signal, read by several), at
  // its own width, prints inside that operator's expression, as a person would write it,
  // rather than as a wire of its own; nested at most max_inline_depth deep, so that a line
  // stays readable. Not a product (Verilog sizes a * b by its operands, not its result) nor an
  // arithmetic right shift (an unsigned context makes >>> shift in zeros): those keep their
  // wires. Returns how deep it nests
  // (1: its operands are signals), or 0 for a wire of its own; operands are decided first.
  static constexpr int max_inline_depth = 3;
  int inline_depth(std::uint32_t id) const {
    const node& nd = m_.nodes[id];
    if (!nd.name.empty() || is_source(nd.kind) || nd.kind == op::mul || nd.kind == op::resize || nd.kind == op::slice) return 0;
    if ((nd.kind == op::shr || nd.kind == op::shr_var) && nd.is_signed) return 0;
    if (users_[id].empty() || used_as_register_input(id)) return 0;
    for (const auto& p : m_.outputs)
      if (p.node == id) return 0;
    // Shared, only the inverse of a signal: ~x reads as well as a name for it would.
    if (users_[id].size() > 1 && !(nd.kind == op::bit_not && is_wire_backed(nd.in[0]))) return 0;
    int depth = 1;
    for (auto operand : nd.in) depth = std::max(depth, inline_depth_[operand] + 1);
    if (depth > max_inline_depth) return 0;
    for (auto user : users_[id])
      if (!reads_at_own_width(m_.nodes[user], id)) return 0;
    return depth;
  }

  // Prefix operators (~x, &x, |x, ^x) bind tighter than any operator around them.
  static bool is_prefix(op kind) {
    return kind == op::bit_not || kind == op::reduce_and || kind == op::reduce_or || kind == op::reduce_xor;
  }

  std::string claim(const std::string& wanted) { return claims_.claim(wanted); }

  // A memory whose read data is always 0: never read (its read register keeps its first
  // value), or never written and without contents (a read-only memory of zeros).
  bool reads_only_zero(const memory& mem) const {
    const node& ren = m_.nodes[mem.ren];
    if (ren.kind == op::constant && ren.value == 0) return true;
    const node& wen = m_.nodes[mem.wen];
    if (wen.kind != op::constant || wen.value != 0) return false;
    return std::all_of(mem.init.begin(), mem.init.end(), [](u128 w) { return w == 0; });
  }

  std::string pipeline_reg_name(const reg& r) {
    const node& src = m_.nodes[r.delayed];
    std::string base;
    if (!src.name.empty()) base = src.name;
    else if (src.kind == op::reg && !m_.regs[static_cast<std::size_t>(src.param)].name.empty())
      base = m_.regs[static_cast<std::size_t>(src.param)].name;
    else base = fmt::format("{}{}", op_name(src.kind), r.delayed);
    // A value delayed through several stages keeps its base name: p1_x, p2_x.
    if (base.size() > 3 && base[0] == 'p' && std::isdigit(static_cast<unsigned char>(base[1]))) {
      const auto underscore = base.find('_');
      if (underscore != std::string::npos) base = base.substr(underscore + 1);
    }
    return fmt::format("p{}_{}", r.stage, base);
  }

  void name_signals() {
    name_.assign(m_.nodes.size(), "");
    claims_.reserve("_unused");
    // Verilator hides a signal named like its module (VARHIDDEN; of the top module, it cannot
    // Verilate it).
    claims_.reserve(verilog_module_name(m_));
    for (const auto& n : ports_.inputs) claims_.reserve(n);
    for (const auto& n : ports_.outputs) claims_.reserve(n);
    for (std::size_t i = 0; i < m_.inputs.size(); ++i) {
      name_[m_.inputs[i].node] = ports_.inputs[i];
      usage_.declare(ports_.inputs[i], m_.inputs[i].width);
    }
    reg_names_.resize(m_.regs.size());
    std::vector<std::string> anonymous_regs;
    for (std::size_t i = 0; i < m_.regs.size(); ++i) {
      const reg& r = m_.regs[i];
      reg_names_[i] = claim(r.stage >= 0 && r.delayed != none ? pipeline_reg_name(r) : r.name);
      name_[r.q] = reg_names_[i];
      usage_.declare(reg_names_[i], r.width);
      if (is_anonymous_name(reg_names_[i])) anonymous_regs.push_back(reg_names_[i]);
    }
    if (!anonymous_regs.empty()) {
      const std::size_t shown = std::min<std::size_t>(6, anonymous_regs.size());
      warnings_.push_back(fmt::format(
          "{}: {} register{} without a source name ({}{}): name the value{} with hls::name, or in an hls::scope",
          verilog_module_name(m_), anonymous_regs.size(), anonymous_regs.size() == 1 ? "" : "s",
          fmt::join(anonymous_regs.begin(), anonymous_regs.begin() + static_cast<std::ptrdiff_t>(shown), ", "),
          shown < anonymous_regs.size() ? ", ..." : "", anonymous_regs.size() == 1 ? " it delays" : "s they delay"));
    }
    for (const auto& mem : m_.memories) {
      mem_names_.push_back(claim(mem.name));
      name_[mem.rdata] = claim(mem.name + "_q");
      usage_.declare(name_[mem.rdata], mem.width);
    }
    for (const auto& inst : m_.instances) {
      // Nor may an instance be named like a signal of its module (VARHIDDEN).
      const auto inner = names_of_.find(inst.module_name);
      inst_names_.push_back(inner != names_of_.end() ? claims_.claim(inst.name, inner->second) : claim(inst.name));
      for (auto id : inst.outputs) {
        name_[id] = claim(m_.nodes[id].name);
        usage_.declare(name_[id], m_.nodes[id].width);
      }
    }
    // Named constants (the states of a state machine) are localparams, in capitals.
    for (std::uint32_t id = 0; id < m_.nodes.size(); ++id) {
      const node& nd = m_.nodes[id];
      if (!reachable_[id] || nd.kind != op::constant || nd.name.empty()) continue;
      std::string upper = legal_name(nd.name);
      std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
      name_[id] = claim(upper);
      localparams_.push_back(id);
    }
    // In the order of their values: an enum's states as the source lists them.
    std::stable_sort(localparams_.begin(), localparams_.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return m_.nodes[a].value < m_.nodes[b].value; });
    // An unnamed operator that only drives one output is printed as that output's assign.
    std::map<std::uint32_t, int> output_uses;
    for (const auto& p : m_.outputs) ++output_uses[p.node];
    for (std::size_t i = 0; i < m_.outputs.size(); ++i) {
      const port& p = m_.outputs[i];
      const node& nd = m_.nodes[p.node];
      if (nd.name.empty() && !is_source(nd.kind) && !inlinable(p.node) && users_[p.node].empty() &&
          output_uses[p.node] == 1 && !used_as_register_input(p.node)) {
        name_[p.node] = ports_.outputs[i];
        output_assigns_.insert(p.node);
      }
    }
    // Preferred names for other unnamed wires: the register they load.
    std::map<std::uint32_t, std::string> preferred;
    for (std::size_t i = 0; i < m_.regs.size(); ++i) {
      const reg& r = m_.regs[i];
      if (r.stage < 0 && r.next != none && !preferred.count(r.next)) preferred[r.next] = reg_names_[i] + "_next";
    }
    // ... the memory port they drive ...
    for (const auto& mem : m_.memories) {
      const std::pair<std::uint32_t, const char*> ports[] = {
          {mem.raddr, "_raddr"}, {mem.ren, "_ren"}, {mem.waddr, "_waddr"}, {mem.wdata, "_wdata"}, {mem.wen, "_wen"}};
      for (const auto& [id, suffix] : ports)
        if (id != none && !preferred.count(id)) preferred[id] = mem.name + suffix;
    }
    // ... the input of a child they drive ...
    for (std::size_t k = 0; k < m_.instances.size(); ++k) {
      const instance& inst = m_.instances[k];
      const module* child = d_.find(inst.module_name);
      if (!child) continue;
      const auto child_ports = verilog_port_names(*child);
      for (std::size_t i = 0; i < inst.inputs.size() && i < child_ports.inputs.size(); ++i)
        if (inst.inputs[i] != none && !preferred.count(inst.inputs[i]))
          preferred[inst.inputs[i]] = inst_names_[k] + "_" + child_ports.inputs[i];
    }
    // ... or the named part they are cut to: countdown = countdown_full[15:0].
    for (std::uint32_t id = 0; id < m_.nodes.size(); ++id) {
      const node& nd = m_.nodes[id];
      if (!reachable_[id] || nd.name.empty() || (nd.kind != op::slice && nd.kind != op::resize)) continue;
      const std::uint32_t x = nd.in[0];
      if (nd.width < m_.nodes[x].width && m_.nodes[x].name.empty() && !is_source(m_.nodes[x].kind) &&
          users_[x].size() == 1 && !preferred.count(x))
        preferred[x] = nd.name + "_full";
    }
    inline_depth_.assign(m_.nodes.size(), 0);
    for (std::uint32_t id = 0; id < m_.nodes.size(); ++id) {
      const node& nd = m_.nodes[id];
      if (!reachable_[id] || is_source(nd.kind) || inlinable(id) || output_assigns_.count(id)) continue;
      if (!preferred.count(id)) {
        inline_depth_[id] = inline_depth(id);
        if (inline_depth_[id] > 0) continue;
      }
      std::string wanted = nd.name;
      if (wanted.empty()) {
        auto it = preferred.find(id);
        wanted = it != preferred.end() ? it->second : equality_test_name(id);
        if (wanted.empty()) wanted = fmt::format("_{}_{}", op_name(nd.kind), id);
      }
      name_[id] = claim(wanted);
      wires_.push_back(id);
      usage_.declare(name_[id], nd.width);
    }
  }

  // A test of a named signal against a constant, shared by several users, reads as the wire
  // state_is_idle (a named constant) or line_is_5; empty for any other node.
  std::string equality_test_name(std::uint32_t id) const {
    const auto e = as_constant_equality(m_.nodes, id);
    if (e.subject == none || name_[e.subject].empty()) return "";
    const node& c = m_.nodes[e.constant];
    if (!c.name.empty()) return name_[e.subject] + "_is_" + legal_name(c.name);
    const bool negative = c.is_signed && ((c.value >> (c.width - 1)) & 1) != 0;
    if (!negative && c.value < 1000000) return fmt::format("{}_is_{}", name_[e.subject], static_cast<unsigned>(c.value));
    return "";
  }

  // A register's reset value: the name of its state when it is tested against named states
  // (state <= IDLE), its literal otherwise.
  std::string reset_value(std::size_t reg_index) const {
    const reg& r = m_.regs[reg_index];
    for (auto id : localparams_) {
      const node& c = m_.nodes[id];
      if (c.width != r.width || c.value != (r.init & mask(r.width))) continue;
      for (auto user : users_[id]) {
        const node& u = m_.nodes[user];
        if (u.kind == op::eq && (u.in[0] == r.q || u.in[1] == r.q)) return name_[id];
      }
    }
    return literal(r.width, r.init);
  }

  // ---- expressions ----

  // A self-contained primary of exactly the node's width.
  std::string primary(std::uint32_t id) {
    const node& nd = m_.nodes[id];
    if (nd.kind == op::constant) return nd.name.empty() ? literal(nd.width, nd.value, nd.is_signed) : name_[id];
    if (inline_depth_[id] > 0) {
      // Prefix operators and concatenations bind tighter than any operator around them;
      // anything else is parenthesised.
      const bool tight = is_prefix(nd.kind) || nd.kind == op::concat;
      return tight ? expression(id) : "(" + expression(id) + ")";
    }
    if (is_wire_backed(id)) {
      usage_.mark_all(name_[id]);
      return name_[id];
    }
    return part_text(id);  // an inlinable resize or slice
  }

  // The operand of a prefix operator. An operand that is itself a prefix operator printed in
  // place is parenthesised: two prefixes in a row lex as another operator (`||x`, `^~x` the
  // XNOR reduction, `--x` a decrement in SystemVerilog; found by genfuzz).
  std::string prefix_operand(std::uint32_t id) {
    const std::string p = primary(id);
    return inline_depth_[id] > 0 && is_prefix(m_.nodes[id].kind) ? "(" + p + ")" : p;
  }

  std::string part(const std::string& name, int width, int hi, int lo) {
    usage_.mark(name, lo, hi);
    if (lo == 0 && hi == width - 1) return name;
    if (hi == lo) return fmt::format("{}[{}]", name, hi);
    return fmt::format("{}[{}:{}]", name, hi, lo);
  }

  std::string as_signed(std::uint32_t id) {
    if (inline_depth_[id] > 0) return "$signed(" + expression(id) + ")";  // self-determined inside $signed()
    const std::string p = primary(id);
    if (is_wire_backed(id) && m_.nodes[id].is_signed) return p;
    return "$signed(" + p + ")";
  }

  // A multiplier operand at its natural width, so that synthesis sees the real multiply.
  std::string mul_operand(std::uint32_t id, int natural_width, bool want_signed) {
    const node& nd = m_.nodes[id];
    if (nd.kind == op::constant) {
      const std::string lit = literal(natural_width, nd.value);
      return want_signed ? "$signed(" + lit + ")" : lit;
    }
    if (nd.kind == op::resize && nd.width > m_.nodes[nd.in[0]].width) {
      const std::uint32_t x = nd.in[0];
      const node& xn = m_.nodes[x];
      if (!want_signed) return primary(x);
      if (xn.is_signed) return as_signed(x);
      return "$signed({1'b0, " + primary(x) + "})";
    }
    return want_signed ? as_signed(id) : primary(id);
  }

  // The fewest bits that hold a constant's value, as a signed operand (a sign bit) or not.
  static int constant_bits(const node& c, bool as_signed) {
    const bool negative = c.is_signed && ((c.value >> (c.width - 1)) & 1) != 0;
    u128 magnitude = (negative ? ~c.value : c.value) & mask(c.width);
    int bits = 0;
    for (; magnitude != 0; magnitude >>= 1) ++bits;
    return std::max(1, bits + (as_signed ? 1 : 0));
  }

  int natural_width(std::uint32_t id) const {
    const node& nd = m_.nodes[id];
    if (nd.kind == op::resize && nd.width > m_.nodes[nd.in[0]].width) {
      const node& x = m_.nodes[nd.in[0]];
      return x.width + ((nd.is_signed && !x.is_signed) ? 1 : 0);
    }
    return nd.width;
  }

  std::string expression(std::uint32_t id) {
    const node& nd = m_.nodes[id];
    auto in = [&](int i) { return nd.in[static_cast<std::size_t>(i)]; };
    const op kind = nd.kind;
    switch (nd.kind) {
      case op::add:
      case op::sub:
      case op::bit_and:
      case op::bit_or:
      case op::bit_xor:
      case op::eq:
      case op::ne:
        return fmt::format("{} {} {}", primary(in(0)), binary_symbol(kind), primary(in(1)));
      case op::lt:
      case op::le: {
        const bool s = m_.nodes[in(0)].is_signed;
        return s ? fmt::format("{} {} {}", as_signed(in(0)), binary_symbol(kind), as_signed(in(1)))
                 : fmt::format("{} {} {}", primary(in(0)), binary_symbol(kind), primary(in(1)));
      }
      case op::mul: {
        // Operands print at natural widths; a folded constant takes the width left over, and
        // at least the bits that hold its value (an unsigned 3 in a signed product is
        // $signed(3'd3): in 2 bits it would read -1; found by genfuzz).
        int wa = natural_width(in(0)), wb = natural_width(in(1));
        if (m_.nodes[in(0)].kind == op::constant) wa = std::max(nd.width - wb, constant_bits(m_.nodes[in(0)], nd.is_signed));
        if (m_.nodes[in(1)].kind == op::constant) wb = std::max(nd.width - wa, constant_bits(m_.nodes[in(1)], nd.is_signed));
        return fmt::format("{} {} {}", mul_operand(in(0), wa, nd.is_signed), binary_symbol(kind),
                           mul_operand(in(1), wb, nd.is_signed));
      }
      case op::neg: return "-" + prefix_operand(in(0));
      case op::bit_not: return "~" + prefix_operand(in(0));
      case op::shl: return fmt::format("{} << {}", primary(in(0)), nd.param);
      case op::shr:
        return nd.is_signed ? fmt::format("{} >>> {}", as_signed(in(0)), nd.param)
                            : fmt::format("{} >> {}", primary(in(0)), nd.param);
      case op::shl_var: return fmt::format("{} << {}", primary(in(0)), primary(in(1)));
      case op::shr_var:
        return nd.is_signed ? fmt::format("{} >>> {}", as_signed(in(0)), primary(in(1)))
                            : fmt::format("{} >> {}", primary(in(0)), primary(in(1)));
      case op::mux: return fmt::format("{} ? {} : {}", primary(in(0)), primary(in(1)), primary(in(2)));
      case op::concat: {
        std::string s = "{";
        for (std::size_t i = 0; i < nd.in.size(); ++i) s += (i ? ", " : "") + primary(nd.in[i]);
        return s + "}";
      }
      case op::slice:
      case op::resize: {
        // A wire of its own (named, or read by a slice): its operand is a part of a signal.
        if (!part_of_signal(in(0))) throw std::logic_error("hls emitter: resize or slice of an expression");
        return part_text(id);
      }
      case op::reduce_and: return "&" + prefix_operand(in(0));
      case op::reduce_or: return "|" + prefix_operand(in(0));
      case op::reduce_xor: return "^" + prefix_operand(in(0));
      default: break;
    }
    throw std::logic_error(std::string("hls emitter: no expression for ") + op_name(nd.kind));
  }

  // ---- text ----

  static std::string decl_type(int width, bool is_signed) {
    return fmt::format("{:<7}{:<8}", is_signed ? "signed" : "", range_text(width));
  }

  // A declaration's fixed-point format as the source has it, as a comment ("  // S42.9");
  // nothing for an integer, or for a value the source reads in more than one format.
  static std::string format_comment(int width, bool is_signed, int frac) {
    if (frac == 0 || frac == node::frac_none || frac == node::frac_mixed) return "";
    return "  // " + fixed_notation(width, frac, is_signed);
  }
  std::string format_comment(const reg& r) const {
    const int frac = r.frac != 0 ? r.frac : r.delayed != none ? m_.nodes[r.delayed].frac : 0;
    return format_comment(r.width, r.is_signed, frac);
  }

  std::string header() const {
    std::string h = "// " + std::string(78, '=') + "\n";
    h += fmt::format("// {}{}\n", verilog_module_name(m_), m_.purpose.empty() ? "" : ": " + m_.purpose);
    h += "//\n// Generated by " + (opt_.generator.empty() ? std::string("hls::net::emit_verilog") : opt_.generator) +
         " from the C++ block";
    if (!m_.source.empty()) h += " in " + m_.source;
    h += ". Do not edit: change the source and\n// regenerate";
    h += opt_.command.empty() ? ".\n" : " with `" + opt_.command + "`.\n";
    h += "//\n";
    if (!m_.timing.empty()) h += "// Timing: " + m_.timing + "\n";
    if (needs_clock(d_, m_)) h += "// Clock: clk, rising edge. Reset: rst, synchronous, active high.\n";
    else h += "// Combinational: no clock, no state.\n";
    for (const auto& note : m_.notes) h += "// " + note + "\n";
    h += "//\n// Ports (fixed-point formats: S<integer bits>.<fraction bits> after the sign):\n";
    std::size_t wn = 4;
    for (const auto* list : {&ports_.inputs, &ports_.outputs})
      for (const auto& n : *list) wn = std::max(wn, n.size());
    // A port whose source name is not a legal Verilog name says what it was.
    auto port_line = [&](const char* dir, const std::string& name, const port& p) {
      const std::string source = name == p.name ? "" : "  (source name: " + p.name + ")";
      return fmt::format("//   {} {:<{}}  {}{}\n", dir, name, wn, p.format, source);
    };
    for (std::size_t i = 0; i < m_.inputs.size(); ++i) h += port_line("input ", ports_.inputs[i], m_.inputs[i]);
    for (std::size_t i = 0; i < m_.outputs.size(); ++i) h += port_line("output", ports_.outputs[i], m_.outputs[i]);
    long long reg_bits = 0, mem_bits = 0;
    for (const auto& r : m_.regs) reg_bits += r.width;
    for (const auto& mem : m_.memories) mem_bits += static_cast<long long>(mem.width) * mem.depth;
    h += fmt::format("//\n// State: {} register bits", reg_bits);
    if (!m_.memories.empty()) h += fmt::format(", {} memory bits", mem_bits);
    h += ".\n";
    for (const auto& pl : m_.pipelines) {
      h += fmt::format("// Pipeline {}: {} stage{}, one item per cycle, all stages advance together.\n", pl.name,
                       pl.stages, pl.stages == 1 ? "" : "s");
    }
    h += "// " + std::string(78, '=') + "\n";
    return h;
  }

  std::string module_head() const {
    std::vector<std::string> lines;
    if (needs_clock(d_, m_)) {
      lines.push_back(fmt::format("  input  wire {}clk", decl_type(1, false)));
      lines.push_back(fmt::format("  input  wire {}rst", decl_type(1, false)));
    }
    for (std::size_t i = 0; i < m_.inputs.size(); ++i)
      lines.push_back(fmt::format("  input  wire {}{}", decl_type(m_.inputs[i].width, m_.inputs[i].is_signed), ports_.inputs[i]));
    for (std::size_t i = 0; i < m_.outputs.size(); ++i)
      lines.push_back(fmt::format("  output wire {}{}", decl_type(m_.outputs[i].width, m_.outputs[i].is_signed), ports_.outputs[i]));
    std::string s = "module " + verilog_module_name(m_) + " (\n";
    for (std::size_t i = 0; i < lines.size(); ++i) s += lines[i] + (i + 1 < lines.size() ? ",\n" : "\n");
    return s + ");\n\n";
  }

  std::string render_body() {
    std::string state, logic, clocked, tail;

    // Named constants, then state declarations.
    for (auto id : localparams_) {
      const node& nd = m_.nodes[id];
      state += fmt::format("  localparam {}{} = {};\n", decl_type(nd.width, nd.is_signed), name_[id],
                           literal(nd.width, nd.value, nd.is_signed));
    }
    for (std::size_t i = 0; i < m_.regs.size(); ++i) {
      const reg& r = m_.regs[i];
      state += fmt::format("  reg  {}{};{}\n", decl_type(r.width, r.is_signed), reg_names_[i], format_comment(r));
    }
    for (std::size_t i = 0; i < m_.memories.size(); ++i) {
      const memory& mem = m_.memories[i];
      state += fmt::format("  // memory {}: {} x {} bits, {}{}\n", mem.name, mem.depth, mem.width,
                           mem.kind == memory_kind::spram ? "single-port SPRAM (no-change read)" : "block RAM",
                           mem.kind == memory_kind::spram ? ""
                           : mem.rdw == read_during_write::read_first ? ", read-first"
                           : mem.rdw == read_during_write::write_first ? ", write-first"
                                                                      : ", read-during-write undefined");
      if (reads_only_zero(mem)) {
        state += "  // (never read, or never written and without contents: it reads 0, and its words are not emitted)\n";
      } else {
        if (mem.kind == memory_kind::block_ram && mem.rdw == read_during_write::undefined) state += "  (* no_rw_check *)\n";
        state += fmt::format("  reg  {}{} [0:{}];\n", decl_type(mem.width, mem.is_signed), mem_names_[i], mem.depth - 1);
      }
      state += fmt::format("  reg  {}{};\n", decl_type(mem.width, mem.is_signed), name_[mem.rdata]);
    }
    for (const auto& inst : m_.instances) {
      for (auto id : inst.outputs) {
        const node& nd = m_.nodes[id];
        state += fmt::format("  wire {}{};\n", decl_type(nd.width, nd.is_signed), name_[id]);
      }
    }

    // Combinational logic, in dependency order.
    for (auto id : wires_) {
      const node& nd = m_.nodes[id];
      logic += fmt::format("  wire {}{} = {};{}\n", decl_type(nd.width, nd.is_signed), name_[id], expression(id),
                           format_comment(nd.width, nd.is_signed, nd.frac));
    }

    // Registers with reset, then pipeline registers grouped by enable.
    std::vector<std::size_t> with_reset, without_reset;
    for (std::size_t i = 0; i < m_.regs.size(); ++i) (m_.regs[i].has_reset ? with_reset : without_reset).push_back(i);
    auto load = [&](std::size_t i, const std::string& indent) {
      const reg& r = m_.regs[i];
      const std::string assign = fmt::format("{} <= {};", reg_names_[i], primary(r.next));
      if (r.enable == none) return indent + assign + "\n";
      const node& en = m_.nodes[r.enable];
      if (en.kind == op::constant) return en.value ? indent + assign + "\n" : std::string();
      return fmt::format("{}if ({}) {}\n", indent, primary(r.enable), assign);
    };
    if (!with_reset.empty()) {
      clocked += "  always @(posedge clk) begin\n    if (rst) begin\n";
      for (auto i : with_reset)
        clocked += fmt::format("      {} <= {};\n", reg_names_[i], reset_value(i));
      clocked += "    end else begin\n";
      for (auto i : with_reset) clocked += load(i, "      ");
      clocked += "    end\n  end\n\n";
    }
    if (!without_reset.empty()) {
      clocked += "  // pipeline registers (no reset: only their valid bits are reset)\n";
      clocked += "  always @(posedge clk) begin\n";
      for (auto i : without_reset) clocked += load(i, "    ");
      clocked += "  end\n\n";
    }

    // Memories, in the forms Yosys maps to block RAM and SPRAM.
    for (std::size_t i = 0; i < m_.memories.size(); ++i) {
      const memory& mem = m_.memories[i];
      const std::string& mn = mem_names_[i];
      const std::string& q = name_[mem.rdata];
      if (reads_only_zero(mem)) {
        // Words nothing drives, or nothing reads, would fail lint (UNDRIVEN, UNUSEDSIGNAL) and
        // read X in a four-state simulator.
        const node& en = m_.nodes[mem.ren];
        const std::string load = fmt::format("{} <= {};", q, literal(mem.width, 0, mem.is_signed));
        clocked += "  always @(posedge clk) begin\n";
        clocked += en.kind == op::constant ? "    " + load + "\n" : fmt::format("    if ({}) {}\n", primary(mem.ren), load);
        clocked += "  end\n\n";
        continue;
      }
      if (!mem.init.empty()) {
        clocked += "  initial begin\n";
        for (std::size_t a = 0; a < mem.init.size(); ++a) {
          if (mem.init[a] != 0) clocked += fmt::format("    {}[{}] = {};\n", mn, a, literal(mem.width, mem.init[a]));
        }
        clocked += "  end\n";
      }
      if (mem.kind == memory_kind::spram) {
        const std::string addr = claim(mem.name + "_addr");
        usage_.declare(addr, mem.addr_width);
        usage_.mark_all(addr);
        logic += fmt::format("  wire {}{} = {} ? {} : {};\n", decl_type(mem.addr_width, false), addr, primary(mem.wen),
                             primary(mem.waddr), primary(mem.raddr));
        clocked += fmt::format("  always @(posedge clk) begin\n    if ({}) {}[{}] <= {};\n    else if ({}) {} <= {}[{}];\n  end\n\n",
                               primary(mem.wen), mn, addr, primary(mem.wdata), primary(mem.ren), q, mn, addr);
      } else {
        std::string read = fmt::format("{}[{}]", mn, primary(mem.raddr));
        if (mem.rdw == read_during_write::write_first) {
          read = fmt::format("({} && {} == {}) ? {} : {}", primary(mem.wen), primary(mem.waddr), primary(mem.raddr),
                             primary(mem.wdata), read);
        }
        // A constant-1 enable drops its `if`; a write that never happens (a ROM) is left out.
        auto guarded = [&](std::uint32_t enable, const std::string& assignment) {
          const node& en = m_.nodes[enable];
          if (en.kind == op::constant && en.value) return "    " + assignment + "\n";
          if (en.kind == op::constant && enable == mem.wen) return std::string();
          return fmt::format("    if ({}) {}\n", primary(enable), assignment);
        };
        clocked += "  always @(posedge clk) begin\n";
        clocked += guarded(mem.wen, fmt::format("{}[{}] <= {};", mn, primary(mem.waddr), primary(mem.wdata)));
        clocked += guarded(mem.ren, fmt::format("{} <= {};", q, read));
        clocked += "  end\n\n";
      }
    }

    // Instances.
    for (std::size_t k = 0; k < m_.instances.size(); ++k) {
      const instance& inst = m_.instances[k];
      const module* child = d_.find(inst.module_name);
      if (!child) throw std::logic_error("hls emitter: unknown module " + inst.module_name);
      std::vector<std::pair<std::string, std::string>> conns;
      if (needs_clock(d_, *child)) {
        conns.emplace_back("clk", "clk");
        conns.emplace_back("rst", "rst");
      }
      const auto child_ports = verilog_port_names(*child);
      for (std::size_t i = 0; i < inst.inputs.size(); ++i) conns.emplace_back(child_ports.inputs[i], primary(inst.inputs[i]));
      for (std::size_t i = 0; i < inst.outputs.size(); ++i) conns.emplace_back(child_ports.outputs[i], name_[inst.outputs[i]]);
      std::size_t w = 0;
      for (const auto& c : conns) w = std::max(w, c.first.size());
      clocked += fmt::format("  {} {} (\n", verilog_module_name(*child), inst_names_[k]);
      for (std::size_t i = 0; i < conns.size(); ++i)
        clocked += fmt::format("    .{:<{}} ({}){}\n", conns[i].first, w, conns[i].second, i + 1 < conns.size() ? "," : "");
      clocked += "  );\n\n";
    }

    // Outputs.
    for (std::size_t i = 0; i < m_.outputs.size(); ++i) {
      const port& p = m_.outputs[i];
      const std::string rhs = output_assigns_.count(p.node) ? expression(p.node) : primary(p.node);
      tail += fmt::format("  assign {} = {};\n", ports_.outputs[i], rhs);
    }

    // Every computed bit that nothing reads, so that -Wall reports no unused signal.
    if (needs_clock(d_, m_)) {
      usage_.declare("clk", 1);
      usage_.mark_all("clk");
      usage_.declare("rst", 1);
      if (std::any_of(m_.regs.begin(), m_.regs.end(), [](const reg& r) { return r.has_reset; })) usage_.mark_all("rst");
      for (const auto& inst : m_.instances) {
        if (needs_clock(d_, *d_.find(inst.module_name))) usage_.mark_all("rst");
      }
    }
    const auto unused = usage_.unused_parts();
    std::string sink;
    if (!unused.empty()) {
      sink = "\n  // Bits that are computed but not read (kept so that lint shows nothing else is unused).\n";
      sink += "  wire _unused = &{1'b0";
      for (const auto& u : unused) sink += ", " + u;
      sink += ", 1'b0};\n";
    }

    std::string body;
    if (!state.empty()) body += "  // ---- state ----\n" + state + "\n";
    if (!logic.empty()) body += "  // ---- combinational logic ----\n" + logic + "\n";
    body += clocked;
    body += tail + sink + "\n";
    return body;
  }

  const design& d_;
  const module& m_;
  const emit_options& opt_;
  const std::map<std::string, std::set<std::string>>& names_of_;
  std::vector<bool> reachable_;
  std::vector<std::vector<std::uint32_t>> users_;
  port_names ports_;
  std::vector<std::string> name_;
  name_claims claims_;
  std::vector<std::string> reg_names_, mem_names_, inst_names_;
  std::vector<std::uint32_t> localparams_;
  std::vector<std::string> warnings_;
  std::vector<std::uint32_t> wires_;
  std::vector<int> inline_depth_;  // > 0: printed inside its user's expression, this deep
  std::set<std::uint32_t> output_assigns_;
  bit_usage usage_;
};

}  // namespace

bool needs_clock(const design& d, const module& m) {
  if (!m.regs.empty() || !m.memories.empty()) return true;
  for (const auto& inst : m.instances) {
    const module* child = d.find(inst.module_name);
    if (child && needs_clock(d, *child)) return true;
  }
  return false;
}

std::vector<emitted_file> emit_verilog(const design& d0, const emit_options& options) {
  std::vector<emitted_file> files;
  // A test's fault changes the netlist, not the printer: the Verilog shows what was emitted.
  const design faulty = options.fault ? with_fault(d0, *options.fault) : design{};
  const design& d = options.fault ? faulty : d0;
  std::map<std::string, std::set<std::string>> names_of;  // children come before parents
  for (const auto& m : d.modules) {
    module_emitter e(d, m, options, names_of);
    const std::string name = verilog_module_name(m);
    files.push_back({name + ".v", name, e.run(), e.warnings()});
    names_of[m.name] = e.names();
  }
  return files;
}

}  // namespace hls::net
