// Streams from port names: <name>_valid anchors a stream, <name>_data* and <name>_ready join it.
#include "tb/streams.hpp"

#include <string_view>

#include "tb/port_index.hpp"

namespace tailor::tb {

namespace {

constexpr std::string_view valid_suffix = "_valid";

bool is_data_of(std::string_view port, const std::string& stream) {
  const std::string data = stream + "_data";
  return port == data || (port.size() > data.size() + 1 && port.starts_with(data + "_"));
}

void add_streams(const std::vector<port_info>& side, const std::vector<port_info>& other, bool into_block,
                 std::vector<stream>& out) {
  for (std::size_t i = 0; i < side.size(); ++i) {
    const std::string_view n = side[i].name;
    if (side[i].width != 1 || n.size() <= valid_suffix.size() || !n.ends_with(valid_suffix)) continue;
    stream s{std::string(n.substr(0, n.size() - valid_suffix.size())), into_block, i, {}, std::nullopt};
    for (std::size_t j = 0; j < side.size(); ++j) {
      if (is_data_of(side[j].name, s.name)) s.data.push_back(j);
    }
    if (const auto r = find_port(other, s.name + "_ready"); r && other[*r].width == 1) s.ready = r;
    out.push_back(std::move(s));
  }
}

}  // namespace

std::vector<stream> find_streams(const std::vector<port_info>& inputs, const std::vector<port_info>& outputs) {
  std::vector<stream> streams;
  add_streams(inputs, outputs, true, streams);
  add_streams(outputs, inputs, false, streams);
  return streams;
}

}  // namespace tailor::tb
