// The iCEBreaker's pin constraints against the DVI PMOD's connector order and the board's
// PMOD pins, so that a colour bit cannot be crossed by a typing slip in the PCF.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

// iCEBreaker v1.0 schematic: FPGA pins of PMOD1A and PMOD1B, connector pins 1-4 then 7-10.
constexpr std::array<int, 8> pmod1a = {4, 2, 47, 45, 3, 48, 46, 44};
constexpr std::array<int, 8> pmod1b = {43, 38, 34, 31, 42, 36, 32, 28};
// 1BitSquared 12-bit DVI PMOD: the signal on each connector pin, in the same order.
const std::array<std::string, 8> dvi_connector_a = {"dvi_r[3]", "dvi_r[1]", "dvi_g[3]", "dvi_g[1]",
                                                    "dvi_r[2]", "dvi_r[0]", "dvi_g[2]", "dvi_g[0]"};
const std::array<std::string, 8> dvi_connector_b = {"dvi_b[3]", "dvi_clk", "dvi_b[0]", "dvi_hsync",
                                                    "dvi_b[2]", "dvi_b[1]", "dvi_de",  "dvi_vsync"};

// set_io lines of a PCF: signal to package pin (comments and -nowarn ignored).
std::map<std::string, int> read_pcf(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::map<std::string, int> pins;
  std::string line;
  while (std::getline(in, line)) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string command, signal;
    if (!(words >> command) || command != "set_io") continue;
    while (words >> signal && signal.rfind("-", 0) == 0) {
    }
    int pin = 0;
    EXPECT_TRUE(static_cast<bool>(words >> pin)) << path << ": no pin for " << signal;
    EXPECT_FALSE(pins.count(signal)) << path << ": " << signal << " constrained twice";
    pins[signal] = pin;
  }
  return pins;
}

TEST(IcebreakerPinout, DviPmodMatchesConnectorOrderAndBoardPins) {
  const auto pins = read_pcf(std::string(TAILOR_SOURCE_DIR) + "/constraints/icebreaker.pcf");
  for (std::size_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(pins.count(dvi_connector_a[i])) << dvi_connector_a[i];
    EXPECT_EQ(pins.at(dvi_connector_a[i]), pmod1a[i]) << dvi_connector_a[i] << " on PMOD1A";
    ASSERT_TRUE(pins.count(dvi_connector_b[i])) << dvi_connector_b[i];
    EXPECT_EQ(pins.at(dvi_connector_b[i]), pmod1b[i]) << dvi_connector_b[i] << " on PMOD1B";
  }
}

TEST(IcebreakerPinout, NoPackagePinUsedTwice) {
  std::map<int, std::string> by_pin;
  for (const auto& [signal, pin] : read_pcf(std::string(TAILOR_SOURCE_DIR) + "/constraints/icebreaker.pcf")) {
    EXPECT_FALSE(by_pin.count(pin)) << "pin " << pin << ": " << by_pin[pin] << " and " << signal;
    by_pin[pin] = signal;
  }
}

}  // namespace
