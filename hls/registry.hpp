// The catalogue of blocks that the generator can emit, with their parameters and the
// configurations shipped in rtl/.
#pragma once

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "hls/netlist.hpp"

namespace hls {

struct block_param {
  std::string name;
  std::string help;
  long long default_value = 0;
  std::vector<long long> choices;  // compile-time parameters: the instantiated values
  long long min_value = 0;         // run-time parameters (choices empty): a range
  long long max_value = 0;
};

using param_values = std::map<std::string, long long>;

struct block_entry {
  std::string name;
  std::string help;
  std::string source;  // header that defines the block, for the emitted header comment
  std::vector<block_param> params;
  std::function<net::design(const param_values&)> build;
  std::vector<param_values> shipped;  // configurations emitted into rtl/
};

struct registry_error : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class registry {
 public:
  void add(block_entry e);
  const std::vector<block_entry>& entries() const { return entries_; }
  const block_entry& find(const std::string& name) const;
  // Checks names and values given as text ("stages=4") and fills in defaults.
  param_values resolve(const block_entry& e, const std::vector<std::string>& assignments) const;
  net::design build(const block_entry& e, const param_values& values) const;
  static std::string describe(const param_values& values);

 private:
  std::vector<block_entry> entries_;
};

// Calls f.template operator()<V>() for the V among Vs equal to value (a compile-time
// parameter chosen at run time); the registry has already checked that it is one of them.
template <long long... Vs, class F>
auto dispatch(long long value, F&& f) {
  using R = decltype(f.template operator()<(Vs, ...)>());
  R result{};
  bool found = false;
  ((value == Vs ? (result = f.template operator()<Vs>(), found = true) : false), ...);
  if (!found) throw registry_error("hls: value " + std::to_string(value) + " was not instantiated");
  return result;
}

}  // namespace hls
