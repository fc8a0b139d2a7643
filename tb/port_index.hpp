// Finds a port of a block by its name, so stimulus never depends on declaration order.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "tb/view.hpp"

namespace tailor::tb {

// The index of the port `name` in `ports`, or none.
std::optional<std::size_t> find_port(const std::vector<port_info>& ports, std::string_view name);

// The index of the port `name`; std::invalid_argument naming the block, the direction
// ("input" or "output"), the port and the ports there are when it has none of that name.
std::size_t port_index(const std::vector<port_info>& ports, std::string_view name, std::string_view block,
                       std::string_view direction);

}  // namespace tailor::tb
