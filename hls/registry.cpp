// Block catalogue: lookup with helpful errors, parameter parsing and checking.
#include "hls/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>

namespace hls {

void registry::add(block_entry e) {
  for (const auto& x : entries_) {
    if (x.name == e.name) throw registry_error("hls: block '" + e.name + "' registered twice");
  }
  entries_.push_back(std::move(e));
}

const block_entry& registry::find(const std::string& name) const {
  for (const auto& e : entries_) {
    if (e.name == name) return e;
  }
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  throw registry_error(fmt::format("unknown block '{}'; the blocks are: {}", name, known));
}

param_values registry::resolve(const block_entry& e, const std::vector<std::string>& assignments) const {
  param_values values;
  for (const auto& p : e.params) values[p.name] = p.default_value;
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos) throw registry_error(fmt::format("parameter '{}': expected name=value", a));
    const std::string name = a.substr(0, eq), text = a.substr(eq + 1);
    auto it = std::find_if(e.params.begin(), e.params.end(), [&](const block_param& p) { return p.name == name; });
    if (it == e.params.end()) {
      std::string known;
      for (const auto& p : e.params) known += (known.empty() ? "" : ", ") + p.name;
      throw registry_error(fmt::format("block '{}' has no parameter '{}' (its parameters: {})", e.name, name,
                                       known.empty() ? "none" : known));
    }
    long long v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size()) {
      throw registry_error(fmt::format("parameter '{}' of block '{}': '{}' is not an integer", name, e.name, text));
    }
    if (!it->choices.empty()) {
      if (std::find(it->choices.begin(), it->choices.end(), v) == it->choices.end()) {
        throw registry_error(fmt::format("parameter '{}' of block '{}' is a compile-time width: {} is not one of the "
                                         "instantiated values {}",
                                         name, e.name, v, fmt::join(it->choices, ", ")));
      }
    } else if (v < it->min_value || v > it->max_value) {
      throw registry_error(fmt::format("parameter '{}' of block '{}' must be in {}..{}, got {}", name, e.name,
                                       it->min_value, it->max_value, v));
    }
    values[name] = v;
  }
  return values;
}

net::design registry::build(const block_entry& e, const param_values& values) const {
  net::design d = e.build(values);
  for (auto& m : d.modules) {
    if (m.source.empty()) m.source = e.source;
  }
  return d;
}

std::string registry::describe(const param_values& values) {
  std::string s;
  for (const auto& [k, v] : values) s += fmt::format("{}{}={}", s.empty() ? "" : " ", k, v);
  return s;
}

}  // namespace hls
