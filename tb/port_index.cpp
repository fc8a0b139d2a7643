// Port lookup by name, with an error that lists the ports there are.
#include "tb/port_index.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace tailor::tb {

std::optional<std::size_t> find_port(const std::vector<port_info>& ports, std::string_view name) {
  for (std::size_t i = 0; i < ports.size(); ++i) {
    if (ports[i].name == name) return i;
  }
  return std::nullopt;
}

std::size_t port_index(const std::vector<port_info>& ports, std::string_view name, std::string_view block,
                       std::string_view direction) {
  if (const auto i = find_port(ports, name)) return *i;
  std::string known;
  for (const auto& p : ports) known += (known.empty() ? "" : ", ") + p.name;
  throw std::invalid_argument(fmt::format("block '{}' has no {} port '{}' (its {}s: {})", block, direction, name,
                                          direction, known.empty() ? "none" : known));
}

}  // namespace tailor::tb
