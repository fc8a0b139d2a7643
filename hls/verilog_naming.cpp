// Counts named and anonymous declarations in emitted Verilog (the naming report's figures).
#include "hls/verilog_naming.hpp"

#include <cctype>
#include <sstream>

#include "hls/netlist.hpp"

namespace hls::net {

namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// `mux58`, `shr_var873`: an operator's netlist name and a node number.
bool is_operator_and_number(std::string_view s) {
  for (int k = 0; k < op_count; ++k) {
    const std::string_view name = op_name(static_cast<op>(k));
    if (s.size() > name.size() && s.substr(0, name.size()) == name && all_digits(s.substr(name.size()))) return true;
  }
  return false;
}

// The identifier after `reg`/`wire`, its optional `signed` and its range.
std::string_view declared_name(std::string_view rest) {
  auto skip_space = [&] {
    while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  };
  skip_space();
  if (rest.substr(0, 7) == "signed ") rest.remove_prefix(7);
  skip_space();
  if (!rest.empty() && rest.front() == '[') rest.remove_prefix(rest.find(']') + 1);
  skip_space();
  std::size_t n = 0;
  while (n < rest.size() && (std::isalnum(static_cast<unsigned char>(rest[n])) || rest[n] == '_' || rest[n] == '$')) ++n;
  return rest.substr(0, n);
}

}  // namespace

bool is_anonymous_name(std::string_view name) {
  if (name.empty() || name.front() == '_') return true;
  // A claim's suffix: `p1_mux12_2`.
  if (const auto u = name.rfind('_'); u != std::string_view::npos && u > 0 && all_digits(name.substr(u + 1)) &&
                                       is_anonymous_name(name.substr(0, u)))
    return true;
  // A pipeline register: p<stage>_<base>.
  if (name.size() > 2 && name[0] == 'p' && std::isdigit(static_cast<unsigned char>(name[1]))) {
    const auto u = name.find('_');
    if (u != std::string_view::npos && all_digits(name.substr(1, u - 1))) return is_operator_and_number(name.substr(u + 1));
  }
  return is_operator_and_number(name);
}

std::vector<naming_figures> count_names(std::string_view verilog) {
  std::vector<naming_figures> out;
  std::istringstream in{std::string(verilog)};
  naming_figures* current = nullptr;
  for (std::string line; std::getline(in, line);) {
    std::string_view l = line;
    if (l.substr(0, 7) == "module ") {
      out.push_back({});
      current = &out.back();
      current->module = std::string(declared_name(l.substr(7)));
      continue;
    }
    if (l.substr(0, 9) == "endmodule") {
      current = nullptr;
      continue;
    }
    if (!current) continue;
    const bool is_reg = l.substr(0, 6) == "  reg ";
    const bool is_wire = l.substr(0, 7) == "  wire ";
    if (!is_reg && !is_wire) continue;
    const std::string_view name = declared_name(l.substr(is_reg ? 6 : 7));
    if (name == "_unused") continue;
    const bool anonymous = is_anonymous_name(name);
    if (is_reg) {
      ++current->registers;
      if (!anonymous) ++current->named_registers;
    } else {
      ++current->wires;
      if (!anonymous) ++current->named_wires;
    }
    if (anonymous) current->anonymous.emplace_back(name);
  }
  return out;
}

}  // namespace hls::net
