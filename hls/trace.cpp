// Tracing a block hierarchy into a design: bind members, run behaviour() once, record drivers.
#include "hls/trace.hpp"

#include <fmt/format.h>

#include "hls/builder.hpp"
#include "hls/verilog_names.hpp"

namespace hls {

namespace {

// The netlist of a module without its name, to tell equal modules apart from different ones.
std::string body_text(const net::module& m) {
  net::module copy = m;
  copy.name.clear();
  return net::to_text(copy);
}

}  // namespace

std::string trace_block(block_base& b, net::design& d) {
  for (auto* member : b.members()) {
    if (auto* c = member->child()) member->set_child_module(trace_block(*c, d));
  }
  net::module m;
  m.name = b.module_name();
  m.purpose = b.purpose();
  m.source = b.source_header();
  m.timing = b.timing();
  m.notes = b.notes();
  {
    net::builder bld(m);
    for (auto* member : b.members()) member->bind(bld);
    b.behaviour();
    if (bld.depth() != 0) throw net::trace_error("hls: behaviour() of '" + m.name + "' left a when() open");
    for (auto* member : b.members()) member->record(bld);
  }
  const std::string body = body_text(m);
  const std::string base = m.name;
  for (int n = 1;; ++n) {
    const std::string candidate = n == 1 ? base : fmt::format("{}_{}", base, n);
    // Names are compared as they are emitted: `a.b` and `a_b` are one Verilog module name.
    const std::string emitted = net::legal_name(candidate);
    const net::module* existing = nullptr;
    for (const auto& other : d.modules) {
      if (net::legal_name(other.name) == emitted) existing = &other;
    }
    if (!existing) {
      m.name = candidate;
      d.modules.push_back(std::move(m));
      return candidate;
    }
    if (existing->name == candidate && body_text(*existing) == body) return candidate;
  }
}

}  // namespace hls
