// The serial fill unit's cycle model against the C-sim: the fly-by's frames from their
// command lists, every pixel written once and equal; bands when the buffer is small.
#include <gtest/gtest.h>

#include <cstdio>

#include "host/fill_commands.hpp"
#include "host/geometry.hpp"
#include "host/to_fixed.hpp"
#include "tb/serial_fill_run.hpp"

namespace {

using namespace tailor;
using C = raster::ir_config;

struct rendered {
  raster::frame_job<C> job;
  raster::csim<C> sim;
  std::vector<std::uint16_t> frame;
  explicit rendered(int f) {
    const auto s = host::builtin_ir_flyby();
    host::quantise_stats q;
    job = host::to_fixed(s, host::project_frame(s, f), host::place_textures(s), q);
    sim.render(job, frame);
  }
};

void expect_frame(const tb::serial_fill_result& r, const std::vector<std::uint16_t>& frame) {
  int wrong = 0, unwritten = 0, twice = 0;
  for (std::size_t i = 0; i < frame.size(); ++i) {
    if (r.writes[i] == 0) ++unwritten;
    if (r.writes[i] > 1) ++twice;
    if (r.frame[i] != frame[i] && wrong++ < 5) {
      ADD_FAILURE() << "pixel (" << i % C::width << ", " << i / C::width << "): serial fill " << r.frame[i] << ", C-sim " << frame[i];
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(unwritten, 0);
  EXPECT_EQ(twice, 0);
  EXPECT_EQ(r.pixels, static_cast<std::uint64_t>(C::width * C::height));
}

}  // namespace

TEST(SerialFill, FlybyFramesEqualTheCsim) {
  for (int f : {0, 25, 59}) {
    const rendered x(f);
    const auto batches = host::fill_batches(x.job, x.sim);
    const auto r = tb::run_serial_fill(batches);
    expect_frame(r, x.frame);
    std::size_t words = 0;
    for (const auto& b : batches) words += b.words.size();
    std::printf("[ serial   ] frame %d: %zu list(s), %zu words, %d spans, %d triangles, %llu cycles\n", f, batches.size(), words,
                batches.front().spans, batches.front().triangles, static_cast<unsigned long long>(r.cycles));
  }
}

TEST(SerialFill, SplitsIntoBandsWhenTheBufferIsSmall) {
  const rendered x(25);
  const auto whole = host::fill_batches(x.job, x.sim);
  const auto bands = host::fill_batches(x.job, x.sim, 3000);
  ASSERT_GT(bands.size(), 1u);
  int next_line = 0;
  for (const auto& b : bands) {
    EXPECT_EQ(b.first_line, next_line);
    EXPECT_LE(b.words.size(), 3000u);
    next_line = b.last_line + 1;
  }
  EXPECT_EQ(next_line, C::height);
  expect_frame(tb::run_serial_fill(bands), x.frame);
  EXPECT_THROW(host::fill_batches(x.job, x.sim, 100), std::runtime_error);  // one line cannot fit
}
