// The serial fill unit's cycle model against the C-sim: the fly-by's frames from their
// command lists, every pixel written once and equal; bands when the buffer is small.
#include <gtest/gtest.h>

#include <cstdio>

#include "host/fill_commands.hpp"
#include "tb/serial_fill_run.hpp"

namespace {

using namespace tailor;
using C = raster::ir_config;

const host::scene& flyby() {
  static const auto s = host::builtin_ir_flyby();
  return s;
}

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
    const auto x = host::prepare_board_frame(flyby(), f);
    const auto& batches = x.batches;
    const auto r = tb::run_serial_fill(batches);
    expect_frame(r, x.pixels);
    std::size_t words = 0;
    for (const auto& b : batches) words += b.words.size();
    std::printf("[ serial   ] frame %d: %zu list(s), %zu words, %d spans, %d triangles, %llu cycles\n", f, batches.size(), words,
                batches.front().spans, batches.front().triangles, static_cast<unsigned long long>(r.cycles));
  }
}

TEST(SerialFill, SplitsIntoBandsWhenTheBufferIsSmall) {
  const auto x = host::prepare_board_frame(flyby(), 25, 3000);
  const auto& bands = x.batches;
  ASSERT_GT(bands.size(), 1u);
  int next_line = 0;
  for (const auto& b : bands) {
    EXPECT_EQ(b.first_line, next_line);
    EXPECT_LE(b.words.size(), 3000u);
    next_line = b.last_line + 1;
  }
  EXPECT_EQ(next_line, C::height);
  expect_frame(tb::run_serial_fill(bands), x.pixels);
  EXPECT_THROW(host::prepare_board_frame(flyby(), 25, 100), std::runtime_error);  // one line cannot fit
}

namespace {
// Frame 25's list cut down to its first span of the wanted kind, n pixels long.
std::vector<tailor::host::fill_batch> one_span(const host::board_frame& x, bool background, bool textured, int n) {
  using L = raster::serial_fill_layout<C>;
  auto b = x.batches.front();
  for (int i = 0; i < b.spans; ++i) {
    const auto lo = b.words[static_cast<std::size_t>(L::first_span + 2 * i)], hi = b.words[static_cast<std::size_t>(L::first_span + 2 * i + 1)];
    const auto s = raster::unpack<raster::serial_span<C, hls::value_domain>>(
        std::array<hls::uint<32>, 1>{hls::uint<32>(static_cast<std::uint32_t>(lo) | (static_cast<std::uint32_t>(hi) << 16))});
    const auto tri = s.tri.to_uint64();
    const bool is_background = tri == static_cast<std::uint64_t>(raster::background_id<C>);
    if (is_background != background) continue;
    if (!background) {
      const auto base = b.words[1] + L::record_words * tri + L::record_words - L::extras_words;
      if (((b.words[base] & 1) != 0) != textured) continue;
    }
    auto t = s;
    t.x0 = raster::pixel_x<C, hls::value_domain>(0);
    t.x1 = raster::pixel_x<C, hls::value_domain>(n - 1);
    const auto w = raster::pack(t)[0];
    b.words[0] = 1;
    b.words[L::first_span] = static_cast<std::uint16_t>(w & 0xffff);
    b.words[L::first_span + 1] = static_cast<std::uint16_t>(w >> 16);
    return {b};
  }
  throw std::runtime_error("no such span in frame 25");
}
}  // namespace

TEST(SerialFill, CyclesAreTheOnesItsTimingStates) {
  using T = raster::serial_fill_timing;
  const auto x = host::prepare_board_frame(flyby(), 25);
  auto cycles = [&](bool background, bool textured, int n) { return static_cast<long long>(tb::run_serial_fill(one_span(x, background, textured, n)).cycles); };
  auto empty = x.batches;
  empty.front().words[0] = 0;
  const long long list = static_cast<long long>(tb::run_serial_fill(empty).cycles);
  EXPECT_EQ(list, T::list_cycles);
  EXPECT_EQ(cycles(true, false, 1), list + T::span_cycles + 1);
  EXPECT_EQ(cycles(true, false, 10) - cycles(true, false, 1), 9);  // a background pixel a cycle
  const long long first = cycles(false, false, 1);
  EXPECT_EQ(first, list + T::span_cycles + T::record_cycles + T::pixel_cycles - raster::attribute_count);
  EXPECT_EQ(cycles(false, false, 10) - first, 9 * T::pixel_cycles);
  EXPECT_EQ(cycles(false, true, 10) - cycles(false, true, 1), 9 * (T::pixel_cycles + T::texel_cycles));
  EXPECT_EQ(cycles(false, true, 1) - first, T::texel_cycles);
}
