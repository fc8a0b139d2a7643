// The geometric visualisation's frames through the colour C-sim (setup, walk, depth test,
// perspective divide, texture sample, packer: the blocks' own functions) against the
// floating-point reference, on the built-in plot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "host/gv_to_fixed.hpp"
#include "reference/gv_reference.hpp"

namespace {

namespace r = tailor::raster;
namespace h = tailor::host;
using C = r::gv_config;

// The reference frame as RGB555 shows it: what the format alone costs.
h::rgb_image quantised(h::rgb_image img) {
  for (auto& c : img.pixels) {
    const int five = std::min(31, (c * 31 + 127) / 255);
    c = static_cast<std::uint8_t>((five << 3) | (five >> 2));
  }
  return img;
}

}  // namespace

TEST(ColourCsim, BuiltinPlotAgainstTheReference) {
  const auto s = h::builtin_gv_plot();
  const auto textures = h::place_gv_textures(s);
  r::colour_csim<C> sim;
  const auto out_dir = std::filesystem::path(TAILOR_BINARY_DIR) / "gv_frames";
  std::filesystem::create_directories(out_dir);
  double worst = 1e9, worst_format = 1e9;
  for (int f = 0; f < s.frames; ++f) {
    const auto window = h::project_lit(s, h::light_gv_frame(s, f, C::width, C::height), C::width, C::height, 256);
    h::gv_quantise_stats q;
    const auto job = h::to_fixed_gv(s, window, textures, q);
    std::vector<std::uint32_t> frame;
    const auto n = sim.render(job, frame);
    const auto got = h::image_of_frame<C>(frame);
    const auto reference = tailor::reference::render_gv(s, f, C::width, C::height).image;
    const double psnr = h::psnr(got, reference), format_psnr = h::psnr(quantised(reference), reference);
    char name[32];
    std::snprintf(name, sizeof name, "csim_%03d.png", f);
    if (f % 15 == 0 || f == s.frames - 1) h::write_png_rgb((out_dir / name).string(), got);
    worst = std::min(worst, psnr);
    worst_format = std::min(worst_format, format_psnr);
    std::printf("[ gv csim ] frame %2d: %zu triangles, %lld fragments, %lld written (%lld textured); PSNR %.2f dB "
                "(RGB555 alone %.2f dB)\n",
                f, job.triangles.size(), n.fragments, n.passed, n.textured, psnr, format_psnr);
    EXPECT_GT(n.passed, 1000);
    // RGB555 alone, the reference rounded to five bits a channel, reaches 39.7 to 40.4 dB: the
    // bar is what the datapath adds to that (MODULATE's c (t + 1) / 256, five-bit texels).
    EXPECT_GE(psnr, 36.0) << "frame " << f;
  }
  std::printf("[ gv csim ] every frame: worst PSNR %.2f dB (RGB555 alone, worst %.2f dB)\n", worst, worst_format);
}

TEST(ColourCsim, DroppingTrianglesThatHoldNoPixelCentreChangesNoPixel) {
  // The host sends no triangle whose bounds hold no pixel centre: a sample of frames drawn
  // with and without them is the same, bit for bit.
  const auto s = h::builtin_gv_plot();
  const auto textures = h::place_gv_textures(s);
  long long dropped = 0, sent = 0;
  for (int f = 0; f < s.frames; f += 6) {
    const auto window = h::project_lit(s, h::light_gv_frame(s, f, C::width, C::height), C::width, C::height, 256);
    h::gv_quantise_stats q_all, q_culled;
    const auto all = h::to_fixed_gv(s, window, textures, q_all, true);
    const auto culled = h::to_fixed_gv(s, window, textures, q_culled);
    EXPECT_EQ(all.triangles.size(), culled.triangles.size() + static_cast<std::size_t>(q_culled.no_pixel));
    r::colour_csim<C> a, b;
    std::vector<std::uint32_t> fa, fb;
    const auto na = a.render(all, fa);
    const auto nb = b.render(culled, fb);
    EXPECT_EQ(fa, fb) << "frame " << f;
    EXPECT_EQ(na.fragments, nb.fragments);
    dropped += q_culled.no_pixel;
    sent += static_cast<long long>(culled.triangles.size());
  }
  std::printf("[ gv csim ] every 6th frame: %lld triangles sent, %lld dropped (no pixel centre in their bounds)\n", sent, dropped);
  EXPECT_GT(dropped, 0);
}
