// Netlist helpers: operator names, lookup, and the text form used in tests and bug reports.
#include "hls/netlist.hpp"

#include <fmt/format.h>

namespace hls::net {

const char* op_name(op kind) {
  switch (kind) {
    case op::constant: return "const";
    case op::input: return "input";
    case op::reg: return "reg";
    case op::mem_rdata: return "mem_rdata";
    case op::inst_out: return "inst_out";
    case op::add: return "add";
    case op::sub: return "sub";
    case op::mul: return "mul";
    case op::neg: return "neg";
    case op::bit_not: return "not";
    case op::bit_and: return "and";
    case op::bit_or: return "or";
    case op::bit_xor: return "xor";
    case op::shl: return "shl";
    case op::shr: return "shr";
    case op::shl_var: return "shl_var";
    case op::shr_var: return "shr_var";
    case op::eq: return "eq";
    case op::ne: return "ne";
    case op::lt: return "lt";
    case op::le: return "le";
    case op::mux: return "mux";
    case op::slice: return "slice";
    case op::concat: return "concat";
    case op::resize: return "resize";
    case op::reduce_and: return "reduce_and";
    case op::reduce_or: return "reduce_or";
    case op::reduce_xor: return "reduce_xor";
  }
  return "?";
}

bool is_source(op kind) {
  return kind == op::constant || kind == op::input || kind == op::reg || kind == op::mem_rdata ||
         kind == op::inst_out;
}

const module* design::find(const std::string& name) const {
  for (const auto& m : modules) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

namespace {

std::string type_text(int width, bool is_signed) { return fmt::format("{}{}", is_signed ? 's' : 'u', width); }

std::string hex(u128 v) {
  const auto hi = static_cast<std::uint64_t>(v >> 64);
  const auto lo = static_cast<std::uint64_t>(v);
  return hi ? fmt::format("0x{:x}{:016x}", hi, lo) : fmt::format("0x{:x}", lo);
}

std::string ref(std::uint32_t id) { return id == none ? "-" : fmt::format("%{}", id); }

}  // namespace

std::string to_text(const module& m) {
  std::string out = fmt::format("module {}\n", m.name);
  for (const auto& p : m.inputs) out += fmt::format("  input {} : {} = {}\n", p.name, type_text(p.width, p.is_signed), ref(p.node));
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const node& n = m.nodes[i];
    std::string line = fmt::format("  %{} = {}", i, op_name(n.kind));
    if (n.kind == op::constant) line += " " + hex(n.value);
    for (std::size_t k = 0; k < n.in.size(); ++k) line += (k ? ", " : " ") + ref(n.in[k]);
    if (n.kind == op::shl || n.kind == op::shr || n.kind == op::slice) line += fmt::format(" #{}", n.param);
    if (n.kind == op::reg || n.kind == op::mem_rdata) line += fmt::format(" [{}]", n.param);
    if (n.kind == op::inst_out) line += fmt::format(" [{}.{}]", n.param, n.param2);
    line += " : " + type_text(n.width, n.is_signed);
    if (!n.name.empty()) line += " \"" + n.name + "\"";
    if (n.pipeline >= 0) line += fmt::format(" @p{}s{}", n.pipeline, n.stage);
    out += line + "\n";
  }
  for (std::size_t i = 0; i < m.regs.size(); ++i) {
    const reg& r = m.regs[i];
    out += fmt::format("  reg[{}] {} : {} q={} next={}", i, r.name.empty() ? "(pipeline)" : r.name,
                       type_text(r.width, r.is_signed), ref(r.q), ref(r.next));
    if (r.enable != none) out += " enable=" + ref(r.enable);
    out += r.has_reset ? " init=" + hex(r.init) : " no-reset";
    if (r.stage >= 0) out += fmt::format(" stage={} delays={}", r.stage, ref(r.delayed));
    out += "\n";
  }
  for (std::size_t i = 0; i < m.memories.size(); ++i) {
    const memory& mem = m.memories[i];
    out += fmt::format("  memory[{}] {} : {} x {} {} rdata={} raddr={} ren={} waddr={} wdata={} wen={}\n", i, mem.name,
                       mem.depth, type_text(mem.width, mem.is_signed),
                       mem.kind == memory_kind::spram ? "spram" : "block_ram", ref(mem.rdata), ref(mem.raddr),
                       ref(mem.ren), ref(mem.waddr), ref(mem.wdata), ref(mem.wen));
  }
  for (const auto& inst : m.instances) {
    out += fmt::format("  instance {} : {} (", inst.name, inst.module_name);
    for (std::size_t k = 0; k < inst.inputs.size(); ++k) out += (k ? ", " : "") + ref(inst.inputs[k]);
    out += ")\n";
  }
  for (const auto& p : m.outputs) out += fmt::format("  output {} : {} = {}\n", p.name, type_text(p.width, p.is_signed), ref(p.node));
  return out;
}

std::string to_text(const design& d) {
  std::string out;
  for (const auto& m : d.modules) out += to_text(m);
  return out;
}

std::vector<bool> live_nodes(const module& m) {
  std::vector<bool> seen(m.nodes.size(), false);
  std::vector<std::uint32_t> stack;
  auto root = [&](std::uint32_t id) {
    if (id != none) stack.push_back(id);
  };
  for (const auto& p : m.outputs) root(p.node);
  for (const auto& r : m.regs) {
    root(r.next);
    root(r.enable);
  }
  for (const auto& mem : m.memories)
    for (auto id : {mem.raddr, mem.ren, mem.waddr, mem.wdata, mem.wen}) root(id);
  for (const auto& inst : m.instances)
    for (auto id : inst.inputs) root(id);
  while (!stack.empty()) {
    const auto id = stack.back();
    stack.pop_back();
    if (seen[id]) continue;
    seen[id] = true;
    for (auto operand : m.nodes[id].in) stack.push_back(operand);
  }
  return seen;
}

constant_equality as_constant_equality(const std::vector<node>& nodes, std::uint32_t id) {
  const node& n = nodes[id];
  if (n.kind != op::eq) return {};
  for (std::size_t k = 0; k < 2; ++k) {
    const std::uint32_t x = n.in[k], c = n.in[1 - k];
    if (nodes[c].kind == op::constant && nodes[x].kind != op::constant) return {x, c};
  }
  return {};
}

}  // namespace hls::net
