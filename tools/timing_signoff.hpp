// Timing sign-off of a routed iCE40 design: the checks that make an fmax figure one that
// covers every path, and a second static timing analysis (icetime) beside nextpnr's.
//
// nextpnr-ice40 0.4 times a DSP, SPRAM or block RAM as a registered cell. Clocked by a
// constant (all its registers bypassed), such a cell gets a clock domain of its own, the
// paths into and out of it are left out of the real clock's figure, and its own delay counts
// 0.1 ns. Its chipdb has no SB_MAC16 delays at all. icetime, from icestorm, times the routed
// design with Lattice's cell delays, the DSP's configurations included.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tailor::bitgen {

// Hard cells (DSP, SPRAM, block RAM) of nextpnr's routed design (--write) whose clock pin is
// not one of the design's clocks: "cell NAME (TYPE): CLK on NET ...", one line each.
std::vector<std::string> cells_off_the_design_clocks(const nlohmann::json& routed, const std::set<std::string>& clocks);

// Clock domains in nextpnr's report (--report) that are not design clocks.
std::vector<std::string> invented_clock_domains(const nlohmann::json& report, const std::set<std::string>& clocks);

// Both checks; a message naming every offending cell and domain, empty when the design passes.
std::string signoff_failures(const nlohmann::json& routed, const nlohmann::json& report, const std::set<std::string>& clocks);

// icetime's critical path of a routed .asc (pins from a PCF, `-nowarn` dropped: icetime
// cannot read it): the path delay and the frequency it allows.
struct icetime_result {
  double path_ns = 0;
  double fmax_mhz = 0;
  std::string log;  // icetime's report
};
icetime_result run_icetime(const std::filesystem::path& asc, const std::filesystem::path& pcf,
                           const std::filesystem::path& work_dir, double clock_mhz);

// icetime's "Total path delay: X ns (Y MHz)" line.
icetime_result parse_icetime(const std::string& log);

}  // namespace tailor::bitgen
