// Sign-off checks on nextpnr's routed design and report, and icetime beside them.
#include "tools/timing_signoff.hpp"

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace tailor::bitgen {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// The clock pin of each hard cell type nextpnr-ice40 places.
const std::map<std::string, std::vector<std::string>>& clock_pins() {
  static const std::map<std::string, std::vector<std::string>> pins = {
      {"ICESTORM_DSP", {"CLK"}}, {"ICESTORM_SPRAM", {"CLOCK"}}, {"ICESTORM_RAM", {"RCLK", "WCLK"}}};
  return pins;
}

constexpr const char* bypassed = "its registers are all bypassed, so the paths through it are not timed against the clock";

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += "  " + l + "\n";
  return s;
}

}  // namespace

std::vector<std::string> cells_off_the_design_clocks(const json& routed, const std::set<std::string>& clocks) {
  std::vector<std::string> found;
  for (const auto& [module_name, module] : routed.at("modules").items()) {
    // Bit number to net name (the first name a bit has).
    std::map<long long, std::string> net_of;
    for (const auto& [net, info] : module.at("netnames").items()) {
      for (const auto& bit : info.at("bits")) {
        if (bit.is_number()) net_of.emplace(bit.get<long long>(), net);
      }
    }
    for (const auto& [cell, info] : module.at("cells").items()) {
      const auto type = info.at("type").get<std::string>();
      const auto pins = clock_pins().find(type);
      if (pins == clock_pins().end()) continue;
      for (const auto& pin : pins->second) {
        const auto& connections = info.at("connections");
        if (!connections.contains(pin) || connections.at(pin).empty()) {
          found.push_back(fmt::format("cell {} ({}): {} unconnected, a constant: {}", cell, type, pin, bypassed));
          continue;
        }
        const auto& bit = connections.at(pin).at(0);
        std::string net = bit.is_string() ? "constant " + bit.get<std::string>() : net_of[bit.get<long long>()];
        if (clocks.count(net)) continue;
        const bool constant = bit.is_string() || net.find("PACKER_GND") != std::string::npos || net.find("PACKER_VCC") != std::string::npos;
        found.push_back(fmt::format("cell {} ({}): {} on {}, {}", cell, type, pin, net,
                                    constant ? std::string("a constant: ") + bypassed : std::string("not one of the design's clocks")));
      }
    }
  }
  return found;
}

std::vector<std::string> invented_clock_domains(const json& report, const std::set<std::string>& clocks) {
  std::vector<std::string> found;
  for (const auto& [name, figures] : report.at("fmax").items()) {
    if (!clocks.count(name)) found.push_back(fmt::format("clock domain {} in nextpnr's report is not one of the design's clocks", name));
  }
  return found;
}

std::string signoff_failures(const json& routed, const json& report, const std::set<std::string>& clocks) {
  const auto cells = cells_off_the_design_clocks(routed, clocks);
  const auto domains = invented_clock_domains(report, clocks);
  if (cells.empty() && domains.empty()) return {};
  std::string names;
  for (const auto& c : clocks) names += (names.empty() ? "" : ", ") + c;
  return fmt::format("timing sign-off failed: the routed fmax would not cover every path (design clocks: {})\n{}{}", names,
                     join(cells), join(domains));
}

icetime_result parse_icetime(const std::string& log) {
  static const std::regex total(R"(Total path delay:\s*([0-9.]+)\s*ns\s*\(([0-9.]+)\s*MHz\))");
  std::smatch m;
  if (!std::regex_search(log, m, total)) throw std::runtime_error("icetime: no 'Total path delay' in its report");
  icetime_result r;
  r.path_ns = std::stod(m[1].str());
  r.fmax_mhz = std::stod(m[2].str());
  r.log = log;
  return r;
}

icetime_result run_icetime(const fs::path& asc, const fs::path& pcf, const fs::path& work_dir, double clock_mhz) {
  std::ifstream in(pcf);
  if (!in) throw std::runtime_error("icetime: cannot read " + pcf.string());
  std::ostringstream plain;
  for (std::string line; std::getline(in, line);) {
    if (const auto at = line.find(" -nowarn"); at != std::string::npos) line.erase(at, 8);
    plain << line << "\n";
  }
  const auto plain_pcf = work_dir / (pcf.stem().string() + "_icetime.pcf");
  const auto report = work_dir / (asc.stem().string() + "_icetime.txt");
  std::ofstream(plain_pcf) << plain.str();
  const auto command = fmt::format("icetime -d up5k -P sg48 -p '{}' -c {} -t '{}' > '{}' 2>&1", plain_pcf.string(), clock_mhz,
                                   asc.string(), report.string());
  const int rc = std::system(command.c_str());
  std::ifstream log(report);
  std::stringstream text;
  text << log.rdbuf();
  // icetime exits 1 when the path misses the clock given with -c; its report is still whole.
  if (rc != 0 && text.str().find("Total path delay") == std::string::npos) {
    throw std::runtime_error("icetime failed, see " + report.string());
  }
  return parse_icetime(text.str());
}

}  // namespace tailor::bitgen
