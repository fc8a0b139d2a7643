// Netlist measurements: counts, state bits, and longest path under the unit-delay model.
#include "hls/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

namespace hls::net {

namespace {
int ceil_log(int value, int base) {
  int levels = 0;
  for (long long reach = 1; reach < value; reach *= base) ++levels;
  return levels;
}
}  // namespace

int delay_of(const node& n, const std::vector<node>& nodes) {
  const int w = n.width;
  switch (n.kind) {
    case op::constant:
    case op::input:
    case op::reg:
    case op::mem_rdata:
    case op::inst_out:
    case op::resize:
    case op::slice:
    case op::concat:
    case op::shl:
    case op::shr: return 0;
    case op::bit_not:
    case op::bit_and:
    case op::bit_or:
    case op::bit_xor:
    case op::mux: return 1;
    case op::reduce_and:
    case op::reduce_or:
    case op::reduce_xor: return std::max(1, ceil_log(nodes[n.in[0]].width, 4));
    case op::add:
    case op::sub:
    case op::neg: return 1 + w / 16;
    case op::eq:
    case op::ne: return std::max(1, ceil_log(nodes[n.in[0]].width, 4));
    case op::lt:
    case op::le: return 1 + nodes[n.in[0]].width / 16;
    case op::mul: return w <= 36 ? 3 : 3 + ceil_log(w, 2);
    case op::shl_var:
    case op::shr_var: return std::max(1, ceil_log(w, 2));
  }
  return 1;
}

module_metrics measure(const module& m) {
  module_metrics r;
  r.name = m.name;
  const auto live = live_nodes(m);
  std::vector<int> arrival(m.nodes.size(), 0);
  for (std::size_t i = 0; i < m.nodes.size(); ++i) {
    const node& n = m.nodes[i];
    int a = 0;
    for (auto in : n.in) a = std::max(a, arrival[in]);
    arrival[i] = a + delay_of(n, m.nodes);
    if (!is_source(n.kind) && live[i]) {
      ++r.nodes;
      ++r.nodes_by_op[op_name(n.kind)];
    }
  }
  auto end_at = [&](std::uint32_t id, const std::string& where) {
    if (id != none && arrival[id] > r.longest_path) {
      r.longest_path = arrival[id];
      r.longest_path_end = where;
    }
  };
  for (const auto& reg : m.regs) {
    (reg.has_reset ? r.register_bits : r.pipeline_register_bits) += reg.width;
    end_at(reg.next, "register " + (reg.name.empty() ? std::string("(pipeline)") : reg.name));
    end_at(reg.enable, "enable of register " + reg.name);
  }
  for (const auto& p : m.outputs) end_at(p.node, "output " + p.name);
  for (const auto& mem : m.memories) {
    r.memory_bits += static_cast<long long>(mem.width) * mem.depth;
    for (auto id : {mem.raddr, mem.ren, mem.waddr, mem.wdata, mem.wen}) end_at(id, "memory " + mem.name);
  }
  for (const auto& inst : m.instances) {
    ++r.instances;
    for (auto id : inst.inputs) end_at(id, "instance " + inst.name);
  }
  r.register_bits += r.pipeline_register_bits;
  return r;
}

design_metrics measure(const design& d) {
  design_metrics out;
  std::map<std::string, module_metrics> by_name;
  for (const auto& m : d.modules) {
    out.modules.push_back(measure(m));
    by_name[m.name] = out.modules.back();
  }
  // Totals over the hierarchy, counting a module once per instance.
  std::function<void(const module&)> add = [&](const module& m) {
    const auto& mm = by_name[m.name];
    out.total_nodes += mm.nodes;
    out.total_register_bits += mm.register_bits;
    out.total_memory_bits += mm.memory_bits;
    out.longest_path = std::max(out.longest_path, mm.longest_path);
    for (const auto& inst : m.instances) add(*d.find(inst.module_name));
  };
  add(d.top());
  return out;
}

std::string to_text(const design_metrics& dm) {
  std::string s;
  for (const auto& m : dm.modules) {
    s += fmt::format("module {}: {} nodes, {} register bits ({} in pipelines), {} memory bits, {} instances, "
                     "longest path {} units (to {})\n",
                     m.name, m.nodes, m.register_bits, m.pipeline_register_bits, m.memory_bits, m.instances,
                     m.longest_path, m.longest_path_end.empty() ? "-" : m.longest_path_end);
    for (const auto& [k, v] : m.nodes_by_op) s += fmt::format("  {:<12} {}\n", k, v);
  }
  s += fmt::format("total over the hierarchy: {} nodes, {} register bits, {} memory bits, longest path {} units\n",
                   dm.total_nodes, dm.total_register_bits, dm.total_memory_bits, dm.longest_path);
  return s;
}

}  // namespace hls::net
