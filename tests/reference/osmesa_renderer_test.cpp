// OSMesa's llvmpipe drawing the gv plot's window triangles (reference/osmesa_renderer): it is
// llvmpipe on one thread, anything else is refused with the reason, and it draws the frames
// the reference draws (PSNR above a bar both ways of giving it perspective), so that
// bench/gv_llvmpipe_bench cannot time a blank or wrong frame.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "host/gv_geometry.hpp"
#include "reference/gv_reference.hpp"
#include "reference/osmesa_renderer.hpp"

namespace {

namespace h = tailor::host;
namespace ref = tailor::reference;
constexpr int width = 512, height = 384;

h::window_frame window_of(const h::scene& s, int f) {
  // The gv C-sim's guard band (tools/tailor_gv_reference.cpp): the triangles it draws.
  return h::project_lit(s, h::light_gv_frame(s, f, width, height), width, height, 256);
}

h::rgb_image background_only(const h::scene& s) {
  h::rgb_image img{width, height, std::vector<std::uint8_t>(3 * width * height)};
  for (std::size_t i = 0; i < img.pixels.size(); ++i)
    img.pixels[i] = static_cast<std::uint8_t>(std::nearbyint(255 * s.background[static_cast<int>(i % 3)]));
  return img;
}

}  // namespace

TEST(OsmesaRenderer, IsLlvmpipeOnOneThread) {
  const auto s = h::builtin_gv_plot();
  ref::osmesa_renderer gl(s, width, height);
  EXPECT_NE(gl.renderer().find("llvmpipe"), std::string::npos) << gl.renderer();
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
  EXPECT_EQ(std::string(std::getenv("LP_NUM_THREADS")), "1");
  std::printf("[ llvmpipe ] %s, %s\n", gl.renderer().c_str(), gl.version().c_str());
}

// Mesa picks its driver once a process, when the first context is made: the refusal is tested
// in a child process of its own (the threadsafe style runs this test alone in a new process).
TEST(OsmesaRendererDeathTest, RefusesAnotherRenderer) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("GALLIUM_DRIVER", "softpipe", 1);
        try {
          ref::osmesa_renderer gl(h::builtin_gv_plot(), width, height);
        } catch (const std::runtime_error& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::exit(3);
        }
        std::exit(0);
      },
      testing::ExitedWithCode(3), "renders with 'softpipe', not llvmpipe");
}

TEST(OsmesaRenderer, FramesAgainstTheReference) {
  const auto s = h::builtin_gv_plot();
  const auto out_dir = std::filesystem::path(TAILOR_BINARY_DIR) / "gv_frames";
  std::filesystem::create_directories(out_dir);
  ref::osmesa_renderer by_w(s, width, height, ref::gl_perspective::by_w);
  ref::osmesa_renderer projective(s, width, height, ref::gl_perspective::projective_texcoords);
  // Frame 0 is setup-limited (triangles under a pixel), frame 30 fill-limited and the most
  // textured. Measured (Mesa 22.3.6): 82.2 and 61.6 dB with w = 1/q, 83.2 and 69.7 dB with
  // projective texture coordinates; over all 60 frames at worst 58.4 and 59.8 dB (8-bit
  // texels and colour). The bar is a few dB under the worst: the C-sim's RGB555 frames (36.5
  // to 39 dB) would fail it, and a frame of background alone scores 24.8 and 11.9 dB.
  constexpr double bar = 55;
  for (const int f : {0, 30}) {
    const auto window = window_of(s, f);
    const auto want = ref::render_gv(s, f, width, height).image;
    const double blank = h::psnr(background_only(s), want);
    for (auto* gl : {&by_w, &projective}) {
      gl->draw(window);
      const auto got = gl->image();
      const double psnr = h::psnr(got, want);
      const bool w = gl == &by_w;
      std::printf("[ llvmpipe ] frame %2d, %s: PSNR %.2f dB against the reference (background alone %.2f dB)\n", f,
                  w ? "w = 1/q" : "projective texture coordinates", psnr, blank);
      EXPECT_GE(psnr, bar) << "frame " << f << (w ? ", w = 1/q" : ", projective");
      char name[40];
      std::snprintf(name, sizeof name, "llvmpipe%s_%03d.png", w ? "" : "_projective", f);
      h::write_png_rgb((out_dir / name).string(), got);
    }
    EXPECT_LT(blank, bar - 20);
  }
}
