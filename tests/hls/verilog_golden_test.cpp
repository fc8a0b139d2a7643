// The emitted Verilog of small blocks against golden text, so any change in names or
// structure shows in review. Set TAILOR_UPDATE_GOLDEN=1 to rewrite the golden files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hls/verilog.hpp"
#include "tests/support/small_blocks.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path golden_dir = fs::path(TAILOR_SOURCE_DIR) / "tests" / "golden";

void expect_golden(const hls::net::design& d) {
  for (const auto& f : hls::net::emit_verilog(d, {.command = "the tests' golden blocks"})) {
    const fs::path p = golden_dir / f.file_name;
    if (std::getenv("TAILOR_UPDATE_GOLDEN")) {
      std::ofstream(p) << f.text;
      continue;
    }
    std::ifstream in(p);
    ASSERT_TRUE(in) << "missing golden file " << p << " (run with TAILOR_UPDATE_GOLDEN=1)";
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_EQ(ss.str(), f.text) << "emitted " << f.file_name << " differs from " << p;
  }
}

}  // namespace

TEST(VerilogGolden, Counter) { expect_golden(hls::trace<tailor::test::counter>()); }
TEST(VerilogGolden, Chooser) { expect_golden(hls::trace<tailor::test::chooser>()); }
TEST(VerilogGolden, Scaler) { expect_golden(hls::trace<tailor::test::scaler>()); }
TEST(VerilogGolden, Memories) { expect_golden(hls::trace<tailor::test::memories>()); }
TEST(VerilogGolden, CounterPair) { expect_golden(hls::trace<tailor::test::counter_pair>()); }

TEST(VerilogGolden, FaultInjectionChangesOneOperator) {
  const auto d = hls::trace<tailor::test::counter>();
  const auto clean = hls::net::emit_verilog(d).front().text;
  hls::net::emit_options o;
  o.fault = hls::net::injected_fault{hls::net::op::add, hls::net::op::sub, 0};
  const auto faulty = hls::net::emit_verilog(d, o).front().text;
  EXPECT_NE(clean, faulty);
  EXPECT_EQ(std::count(clean.begin(), clean.end(), '\n'), std::count(faulty.begin(), faulty.end(), '\n'));
}

TEST(VerilogGolden, FaultTextsParse) {
  using hls::net::op;
  const auto one = hls::net::parse_injected_fault("add:sub");
  EXPECT_EQ(one.from, op::add);
  EXPECT_EQ(one.to, op::sub);
  EXPECT_EQ(one.occurrence, 0);
  EXPECT_EQ(hls::net::parse_injected_fault("eq:ne:3").occurrence, 3);
  EXPECT_EQ(hls::net::parse_injected_fault("add:sub:all").occurrence, hls::net::injected_fault::every_occurrence);
  for (const char* bad : {"add", "add:", "add:frob", "add:sub:x", "add:sub:-1", "add:sub:2x", "add:sub:1:2", ""}) {
    EXPECT_THROW(hls::net::parse_injected_fault(bad), std::invalid_argument) << bad;
  }
}

TEST(VerilogGolden, FaultInjectionOfEveryOccurrence) {
  const auto d = hls::trace<tailor::test::counter_pair>();
  hls::net::emit_options first, every;
  first.fault = hls::net::parse_injected_fault("add:sub");
  every.fault = hls::net::parse_injected_fault("add:sub:all");
  std::string a, b;
  for (const auto& f : hls::net::emit_verilog(d, first)) a += f.text;
  for (const auto& f : hls::net::emit_verilog(d, every)) b += f.text;
  auto count = [](const std::string& s, const std::string& what) {
    int n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
  };
  EXPECT_GT(count(b, " - "), count(a, " - "));
}

// Two prefix operators in a row print with parentheses: ||x does not lex, ^~x is the XNOR
// reduction and --x a decrement in SystemVerilog (found by genfuzz).
TEST(VerilogGolden, PrefixOperatorsOfPrefixOperatorsAreParenthesised) {
  const auto text = hls::net::emit_verilog(hls::trace<tailor::test::prefix_chains>()).front().text;
  for (const char* bad : {"||", "^~", "~&", "~|", "~^"}) EXPECT_EQ(text.find(bad), std::string::npos) << bad << " in\n" << text;
  for (const char* good : {"|(|", "^(~x)", "~(&"}) EXPECT_NE(text.find(good), std::string::npos) << good << " not in\n" << text;
}
