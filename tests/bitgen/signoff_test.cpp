// The sign-off checks on routed designs written out by hand: a hard cell clocked by a
// constant, one on another net, a clock domain the design does not have, icetime's report.
#include <gtest/gtest.h>

#include "tools/timing_signoff.hpp"

namespace {

using nlohmann::json;
using namespace tailor::bitgen;

// A routed design in nextpnr's --write form: net clk is bit 2, the packer's ground bit 9.
json routed_with(const std::string& dsp_clock_bit) {
  return json::parse(R"({"modules": {"top": {
    "netnames": {"clk": {"bits": [2]}, "$PACKER_GND_NET_$glb_clk": {"bits": [9]}, "other": {"bits": [7]}},
    "cells": {
      "core.mul_DSP": {"type": "ICESTORM_DSP", "connections": {"CLK": [)" + dsp_clock_bit + R"(], "A": [3]}},
      "core.buffer_RAM": {"type": "ICESTORM_SPRAM", "connections": {"CLOCK": [2]}},
      "core.lut": {"type": "ICESTORM_LC", "connections": {"CLK": [9]}}}}}})");
}

const json one_domain = json::parse(R"({"fmax": {"clk": {"achieved": 34.1, "constraint": 30}}})");

}  // namespace

TEST(Signoff, PassesWhenEveryHardCellIsOnADesignClock) {
  EXPECT_TRUE(cells_off_the_design_clocks(routed_with("2"), {"clk"}).empty());
  EXPECT_EQ(signoff_failures(routed_with("2"), one_domain, {"clk"}), "");
}

TEST(Signoff, NamesADspClockedByAConstant) {
  const auto found = cells_off_the_design_clocks(routed_with("9"), {"clk"});
  ASSERT_EQ(found.size(), 1u);  // the logic cell on the same net is not a hard cell
  EXPECT_EQ(found[0], "cell core.mul_DSP (ICESTORM_DSP): CLK on $PACKER_GND_NET_$glb_clk, a constant: its registers are all "
                      "bypassed, so the paths through it are not timed against the clock");
  EXPECT_NE(cells_off_the_design_clocks(routed_with("\"0\""), {"clk"}).at(0).find("CLK on constant 0, a constant"), std::string::npos);
  EXPECT_NE(signoff_failures(routed_with("9"), one_domain, {"clk"}).find("core.mul_DSP"), std::string::npos);
}

TEST(Signoff, NamesACellOnAnotherNet) {
  const auto found = cells_off_the_design_clocks(routed_with("7"), {"clk"});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], "cell core.mul_DSP (ICESTORM_DSP): CLK on other, not one of the design's clocks");
}

TEST(Signoff, NamesAnInventedClockDomain) {
  const auto report = json::parse(R"({"fmax": {"clk": {"achieved": 34.1, "constraint": 30},
                                               "$PACKER_GND_NET_$glb_clk": {"achieved": 47.5, "constraint": 30}}})");
  const auto found = invented_clock_domains(report, {"clk"});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0], "clock domain $PACKER_GND_NET_$glb_clk in nextpnr's report is not one of the design's clocks");
  EXPECT_NE(signoff_failures(routed_with("2"), report, {"clk"}).find("$PACKER_GND_NET_$glb_clk in nextpnr's report"), std::string::npos);
}

TEST(Signoff, ReadsIcetimesCriticalPath) {
  const auto r = parse_icetime("...\nTotal number of logic levels: 27\nTotal path delay: 29.22 ns (34.22 MHz)\n");
  EXPECT_DOUBLE_EQ(r.path_ns, 29.22);
  EXPECT_DOUBLE_EQ(r.fmax_mhz, 34.22);
  EXPECT_THROW(parse_icetime("no path here"), std::runtime_error);
}
