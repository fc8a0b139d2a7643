// The configurations the GL driver draws through, by the name TAILOR_CONFIG gives.
#include <stdexcept>

#include "gl/board_link.hpp"

namespace tailor::gl {

const std::vector<const link_configuration*>& gl_configurations() {
  static const std::vector<const link_configuration*> list = {&gv_link_configuration(), &gv32_link_configuration(),
                                                                     &ir_link_configuration()};
  return list;
}

const link_configuration& gl_configuration(const std::string& name) {
  std::string names;
  for (const auto* k : gl_configurations()) {
    if (name == k->name) return *k;
    names += std::string(names.empty() ? "" : ", ") + k->name;
  }
  throw std::invalid_argument("TAILOR_CONFIG: unknown configuration '" + name + "' (" + names + ")");
}

std::unique_ptr<board_link> make_board_link(const std::string& configuration, const std::string& view, bool overlap) {
  const auto& k = gl_configuration(configuration);
  if (&k == &ir_link_configuration()) return make_ir_link(view);
  if (&k == &gv32_link_configuration()) return make_gv32_link(view, overlap);
  return make_gv_link(view, overlap);
}

}  // namespace tailor::gl
