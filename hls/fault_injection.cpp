// Test-only faults: the netlist changed before emission so that a test can prove the
// co-simulation catches a broken emitter.
#include "hls/fault_injection.hpp"

#include <stdexcept>
#include <vector>

namespace hls::net {

injected_fault parse_injected_fault(const std::string& text) {
  auto parse_op = [&](const std::string& s) {
    for (int k = 0; k < op_count; ++k) {
      if (s == op_name(static_cast<op>(k))) return static_cast<op>(k);
    }
    throw std::invalid_argument("unknown operator '" + s + "' in fault '" + text + "'");
  };
  std::vector<std::string> parts;
  for (std::size_t start = 0;;) {
    const auto colon = text.find(':', start);
    parts.push_back(text.substr(start, colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() < 2 || parts.size() > 3) throw std::invalid_argument("fault '" + text + "' is not FROM:TO[:n|:all]");
  injected_fault f{parse_op(parts[0]), parse_op(parts[1]), 0};
  if (parts.size() == 3) {
    if (parts[2] == "all") {
      f.occurrence = injected_fault::every_occurrence;
    } else {
      std::size_t used = 0;
      int n = -1;
      try {
        n = std::stoi(parts[2], &used);
      } catch (const std::exception&) {
      }
      if (n < 0 || used != parts[2].size()) throw std::invalid_argument("fault '" + text + "': n is '" + parts[2] + "', not a count from 0 or all");
      f.occurrence = n;
    }
  }
  return f;
}

design with_fault(design d, const injected_fault& fault) {
  int seen = 0;
  for (auto& m : d.modules) {
    const auto live = live_nodes(m);
    for (std::size_t id = 0; id < m.nodes.size(); ++id) {
      node& n = m.nodes[id];
      if (!live[id] || n.kind != fault.from) continue;
      if (fault.occurrence == injected_fault::every_occurrence || seen == fault.occurrence) n.kind = fault.to;
      ++seen;
    }
  }
  return d;
}

}  // namespace hls::net
