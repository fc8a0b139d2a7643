// Fuzz target: tailor-gen's block parameters, as `tailor-gen emit BLOCK -p name=value ...`
// takes them (gen/main.cpp): the input's first line is the block, each further line
// one -p value. The catalogue's lookup and hls::registry::resolve must reject what is out of
// range with a registry_error; what they accept must be in range, survive a round trip
// through registry::describe, and build and emit Verilog (or be refused with a
// registry_error, as the divider refuses more stages than bits).
#include <algorithm>
#include <sstream>

#include "hls/registry.hpp"
#include "hls/verilog.hpp"
#include "tests/fuzz/fuzz.hpp"
#include "tools/catalogue.hpp"

namespace {

const hls::registry& catalogue() {
  static const hls::registry r = [] {
    hls::registry c;
    tailor::register_all_blocks(c);
    return c;
  }();
  return r;
}

std::vector<std::string> assignments_of(const hls::param_values& values) {
  std::vector<std::string> out;
  std::istringstream in(hls::registry::describe(values));
  for (std::string a; in >> a;) out.push_back(a);
  return out;
}

}  // namespace

// The parameters the tests and the shipped configurations give (tests/CMakeLists.txt, rtl/MANIFEST).
std::vector<std::string> tailor::fuzz::builtin_seeds() {
  std::vector<std::string> seeds = {"divider\nwidth=16\nstages=4", "divider\nwidth=8\nstages=8", "divider\nwidth=8\nstages=16",
                                    "uart_rx\ncycles_per_bit=4", "display_board\ncycles_per_bit=4", "uart_tx\ncycles_per_bit=2",
                                    "fifo\nwidth=16\ndepth=512", "fifo\nwidth=32\ndepth=16", "mac16", "mac16\nwidth=3"};
  return seeds;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> lines;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  if (lines.empty()) return 0;
  const auto& reg = catalogue();
  const hls::block_entry* e = nullptr;
  try {
    e = &reg.find(lines[0]);
  } catch (const hls::registry_error&) {
    tailor::fuzz::note("unknown block");
    return 0;
  }
  const std::vector<std::string> given(lines.begin() + 1, lines.end());
  hls::param_values values;
  try {
    values = reg.resolve(*e, given);
  } catch (const hls::registry_error&) {
    tailor::fuzz::note("parameters rejected");
    return 0;
  }
  if (values.size() != e->params.size()) tailor::fuzz::fail("resolve returned other names than the block's parameters");
  for (const auto& p : e->params) {
    if (!values.count(p.name)) tailor::fuzz::fail("resolve left out parameter " + p.name);
    const long long v = values.at(p.name);
    const bool ok = p.choices.empty() ? v >= p.min_value && v <= p.max_value
                                      : std::find(p.choices.begin(), p.choices.end(), v) != p.choices.end();
    if (!ok) tailor::fuzz::fail("resolve accepted " + p.name + "=" + std::to_string(v) + " outside its range");
  }
  if (reg.resolve(*e, assignments_of(values)) != values) tailor::fuzz::fail("describe() does not resolve to the same values");
  tailor::fuzz::note("parameters accepted");
  hls::net::design d;
  try {
    d = reg.build(*e, values);
  } catch (const hls::registry_error&) {
    tailor::fuzz::note("build refused the combination");
    return 0;
  }
  const auto files = hls::net::emit_verilog(d);
  if (files.empty() || files.front().text.find("module ") == std::string::npos) tailor::fuzz::fail("no Verilog module emitted");
  tailor::fuzz::note("built and emitted");
  return 0;
}
