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
