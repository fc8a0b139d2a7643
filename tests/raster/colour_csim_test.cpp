// The geometric visualisation's frames through the colour C-sim (setup, walk, depth test,
// perspective divide, texture sample, packer: the blocks' own functions) against the
// floating-point reference, on the built-in plot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "host/gv_to_fixed.hpp"
#include "reference/gv_reference.hpp"

namespace {

// Every n-th plot frame of the long specification checks, and fewer random frames (3 under the
// sanitizers: tests/CMakeLists.txt).
#ifdef TAILOR_FRAME_SAMPLE
constexpr int frame_sample = TAILOR_FRAME_SAMPLE;
#else
constexpr int frame_sample = 1;
#endif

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

// The specification of colour_csim's frames: the pipeline's functions called pixel by pixel in
// the plainest way (every plane evaluated at the pixel by plane_value(), the depth test, then
// the divide, the sample, MODULATE and the packer for each pixel that passed). colour_csim
// calls the same functions in a faster order; its frames and counts must be these, bit for bit.
class per_pixel_csim {
 public:
  using V = hls::value_domain;
  using P = C::pixel_format;
  static constexpr int words = C::width * C::height / P::pixels_per_word;

  r::colour_counts render(const r::colour_frame_job<C>& job, std::vector<std::uint32_t>& frame) {
    r::colour_counts n;
    const auto background = r::colour_pixel<C>(
        r::rgb8<V>{hls::uint<8, V>(job.background[0]), hls::uint<8, V>(job.background[1]), hls::uint<8, V>(job.background[2])});
    frame.assign(words, static_cast<std::uint32_t>(r::pack_word<P>(r::word_pixels<P, V>{background, background}).to_uint64()));
    depth_.new_frame();
    auto natural = [](const auto& a, const auto& b) { return a * b; };
    for (const auto& t : job.triangles) {
      ++n.triangles;
      const auto rec = r::run_setup<C>(t);
      if (!static_cast<bool>(rec.valid)) continue;
      ++n.valid_triangles;
      for (auto w = r::walk_start<C>(rec, natural); !static_cast<bool>(r::walk_done<C>(rec, w)); w = r::walk_next<C>(rec, w)) {
        hls::uint<1> nonempty;
        const auto s = r::walk_span<C>(rec, w, r::triangle_id<C, V>(0), nonempty);
        if (!static_cast<bool>(nonempty)) continue;
        ++n.spans;
        const int y = static_cast<int>(s.y.to_uint64());
        const int x0 = static_cast<int>(s.x0.to_uint64()), x1 = static_cast<int>(s.x1.to_uint64());
        for (int x = x0; x <= x1; ++x) pixel(job, rec, x, y, frame, n);
      }
    }
    return n;
  }

 private:
  void pixel(const r::colour_frame_job<C>& job, const r::triangle_record<C, V>& rec, int x, int y,
             std::vector<std::uint32_t>& frame, r::colour_counts& n) {
    r::attribute_values<C, V> values;
    for (int a = 0; a < r::attributes<C>::count; ++a)
      values[a] = r::plane_value<C>(rec.planes[a], hls::uint<C::x_bits, V>(x), r::line_y<C, V>(y), r::natural_product{});
    const auto f = r::fragment_of<C>(values);
    ++n.fragments;
    const std::size_t word = static_cast<std::size_t>(y * C::width + x) / P::pixels_per_word;
    const auto k = static_cast<std::size_t>(x % P::pixels_per_word);
    r::depth_csim<r::depth16>::depths depth{};
    r::depth_csim<r::depth16>::mask covered{};
    depth[k] = f.depth;
    covered[k] = true;
    if (!depth_.test(word, depth, covered, r::depth_func::less, true, 0xffff)[k]) return;
    ++n.passed;
    auto c = f.colour;
    if (static_cast<bool>(rec.shading.textured)) {
      ++n.textured;
      const auto uv = r::perspective_divide<r::colour_divider>(r::divide_request(f.s, f.t, f.q, rec.shading.texture));
      const auto word_at = [&](const hls::uint<r::texture_word_bits, V>& w) {
        const auto i = static_cast<std::size_t>(w.to_uint64());
        return hls::uint<32, V>(i < job.texture_words.size() ? job.texture_words[i] : 0);
      };
      const auto texel = r::sample_texel<r::texel_format::rgb555>(r::texture_request(uv, rec.shading.texture), word_at);
      c = r::modulate(c, texel);
    }
    auto px = r::unpack_word<P>(frame[word]);
    px[k] = r::colour_pixel<C>(c);
    frame[word] = static_cast<std::uint32_t>(r::pack_word<P>(px).to_uint64());
  }

  r::depth_csim<r::depth16> depth_{words};
};

std::uint64_t fnv1a(const std::vector<std::uint32_t>& words) {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto w : words) {
    for (int b = 0; b < 4; ++b) h = (h ^ ((w >> (8 * b)) & 0xff)) * 1099511628211ull;
  }
  return h;
}

void expect_same_counts(const r::colour_counts& a, const r::colour_counts& b, const std::string& where) {
  EXPECT_EQ(a.triangles, b.triangles) << where;
  EXPECT_EQ(a.valid_triangles, b.valid_triangles) << where;
  EXPECT_EQ(a.spans, b.spans) << where;
  EXPECT_EQ(a.fragments, b.fragments) << where;
  EXPECT_EQ(a.passed, b.passed) << where;
  EXPECT_EQ(a.textured, b.textured) << where;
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

TEST(ColourCsim, Gv32PlotAgainstTheReference) {
  // gv32: the same pipeline at 8 bits a channel (RGBA8888 pixels and texels, a 24-bit depth
  // buffer, 1/256-pixel vertices), on a sample of the plot's frames; with no RGB555 rounding
  // it comes closer to the reference than gv does on every frame.
  using C32 = r::gv32_config;
  const auto s = h::builtin_gv_plot();
  const auto textures = h::place_gv_textures<C32>(s);
  const auto textures_gv = h::place_gv_textures(s);
  r::colour_csim<C32> sim;
  r::colour_csim<C> sim_gv;
  double worst = 1e9, least_gain = 1e9;
  for (int f = 0; f < s.frames; f += 10) {
    const auto window = h::project_lit(s, h::light_gv_frame(s, f, C::width, C::height), C::width, C::height, 256);
    h::gv_quantise_stats q;
    std::vector<std::uint32_t> frame, frame_gv;
    const auto n = sim.render(h::to_fixed_gv<C32>(s, window, textures, q), frame);
    const auto n_gv = sim_gv.render(h::to_fixed_gv(s, window, textures_gv, q), frame_gv);
    const auto reference = tailor::reference::render_gv(s, f, C::width, C::height).image;
    const double psnr = h::psnr(h::image_of_frame<C32>(frame), reference);
    const double psnr_gv = h::psnr(h::image_of_frame<C>(frame_gv), reference);
    std::printf("[ gv32 csim ] frame %2d: %lld written; PSNR %.2f dB (gv %.2f dB)\n", f, n.passed, psnr, psnr_gv);
    // gv32 snaps vertices to 1/256 pixel (gv: 1/64), so a few pixel centres on edges differ.
    EXPECT_LE(std::abs(n.fragments - n_gv.fragments), n_gv.fragments / 1000 + 2) << "the coverage, frame " << f;
    // Measured 59.5 to 70.1 dB on this sample (gv: 36.7 to 39.4).
    EXPECT_GE(psnr, 55.0) << "frame " << f;
    worst = std::min(worst, psnr);
    least_gain = std::min(least_gain, psnr - psnr_gv);
  }
  std::printf("[ gv32 csim ] worst PSNR %.2f dB, at least %.2f dB over gv\n", worst, least_gain);
  EXPECT_GT(least_gain, 0.0);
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

// Each frame of the built-in plot, drawn in order by one C-sim (its depth tags running on, a
// real clear every 15th frame): FNV-1a of the colour bank's words (bytes, low first), recorded
// from the per-pixel C-sim that colour_csim was before it stepped its planes along spans (and
// recorded again when s and t gained fraction bits and vertices their plane-exact attributes,
// and when u and v did: GV_CSIM_PRINT_HASHES=1 prints them).
constexpr std::uint64_t plot_frame_hashes[60] = {
    0x771dbb480f05809dull, 0x9973a9f83bed5a7bull, 0xd988a66fd9bc734bull, 0xbe0d757a5d1692adull,  // 0 to 3
    0xe4140fc145d81c72ull, 0x7ae054bc263b721bull, 0x20c138cc8772255dull, 0x74de2e54fe4f2d96ull,  // 4 to 7
    0x1dd16f68bc4785e5ull, 0xa5cd61fe519664e7ull, 0xe6b2a0bad2253d5bull, 0xa17b1a52753f3afaull,  // 8 to 11
    0xdaaf99c49a46c91cull, 0xc92e1a5a11adf17bull, 0x41fc69f751a088f7ull, 0x5b31adef1c2c4a4cull,  // 12 to 15
    0x6fe8675e31798c02ull, 0x6480185444ae3acaull, 0xa2d2f972478252d9ull, 0xe156d51d64cbc7adull,  // 16 to 19
    0xa52f24cbb84e8810ull, 0x05410fe082b5c96eull, 0xa22fbb9ec8a872e0ull, 0x7f91af80c69a5b5bull,  // 20 to 23
    0xb628056d03475dcdull, 0xaff24b512e591d3aull, 0xd8870e2a17653d01ull, 0xa64eae057d7196e2ull,  // 24 to 27
    0x70f663ae538dce5eull, 0xc573cad3e8f05a81ull, 0x5f36025b4966cab6ull, 0xac29e7bbfea9a775ull,  // 28 to 31
    0x3ac71aa4ae6b023eull, 0xe83f64f34c88ddb4ull, 0xf6fb6cfb2ec792aeull, 0xac2f7d17813070d5ull,  // 32 to 35
    0xab2a583a75c5bcc6ull, 0x1ef09da11195bfb5ull, 0x6efe8d690c66899dull, 0x543a1b24e804ef70ull,  // 36 to 39
    0x140871f80ebd8087ull, 0xa1e2c8d2a4670f5dull, 0xc3268fcbabb21c95ull, 0x7c146f9da60db4c3ull,  // 40 to 43
    0x4238f444841c8463ull, 0xef540bcfd29d268eull, 0xe57e00b7b2206cccull, 0x82e8988a4f1417bfull,  // 44 to 47
    0xbc1cc9d7cf9bc682ull, 0x67ab293a4a0bafdcull, 0x6fc692634fe77c85ull, 0x3179d86286f2a568ull,  // 48 to 51
    0xdbb6405d28878e1eull, 0xdfa5224a737ceb9aull, 0xf56616f8ebb92ddbull, 0x8bddd7f87784a485ull,  // 52 to 55
    0xc0c181b723c12d2eull, 0xd8208255ce6e406dull, 0x9a9bcbbb60fdd731ull, 0x6a0914c97409636dull,  // 56 to 59
};

TEST(ColourCsim, BuiltinPlotFramesAreThoseOfThePerPixelSpecification) {
  const auto s = h::builtin_gv_plot();
  const auto textures = h::place_gv_textures(s);
  r::colour_csim<C> sim;
  per_pixel_csim spec;
  ASSERT_EQ(s.frames, 60);
  std::vector<std::uint32_t> got, want;
  const bool print = std::getenv("GV_CSIM_PRINT_HASHES") != nullptr;
  for (int f = 0; f < s.frames; f += frame_sample) {
    const auto window = h::project_lit(s, h::light_gv_frame(s, f, C::width, C::height), C::width, C::height, 256);
    h::gv_quantise_stats q;
    const auto job = h::to_fixed_gv(s, window, textures, q);
    const auto n = sim.render(job, got);
    const auto m = spec.render(job, want);
    const std::string where = "frame " + std::to_string(f);
    expect_same_counts(n, m, where);
    EXPECT_TRUE(got == want) << where << ": the C-sim's frame is not the per-pixel specification's";
    if (print) std::printf("    0x%016llxull,  // %d\n", static_cast<unsigned long long>(fnv1a(want)), f);
    EXPECT_EQ(fnv1a(want), plot_frame_hashes[f]) << where << ": the specification's frame changed";
    EXPECT_EQ(fnv1a(got), plot_frame_hashes[f]) << where;
  }
}

namespace {

// Random frames that the plot does not draw: untextured triangles beside textured ones,
// nearest and bilinear, clamp and repeat, textures of 1 to 2^15 texels a side (past 1024 reads
// as 1024) some of them past the bank's end, both windings (back faces fail setup), spans of
// one pixel, spans at the frame's edges, vertices in the guard band, ties in depth.
r::colour_frame_job<C> random_job(std::mt19937& rng) {
  using V = hls::value_domain;
  r::colour_frame_job<C> job;
  std::uniform_int_distribution<std::uint32_t> word(0, 0xffffffffu);
  job.texture_words.resize(std::uniform_int_distribution<std::size_t>(1, 5000)(rng));
  for (auto& w : job.texture_words) w = word(rng);
  job.background = {static_cast<int>(word(rng) % 256), static_cast<int>(word(rng) % 256), static_cast<int>(word(rng) % 256)};
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto chance = [&](double p) { return uniform(0, 1) < p; };
  const int triangles = std::uniform_int_distribution<int>(1, 400)(rng);
  const double q_flat = uniform(0.05, 1.0);  // every vertex at one depth now and then: ties
  for (int i = 0; i < triangles; ++i) {
    r::input_triangle<C, V> t;
    // Sizes from a pixel to beyond the frame, anywhere in the guard band.
    const double size = std::exp(uniform(std::log(0.5), std::log(900.0)));
    const double cx = uniform(-200, 712), cy = uniform(-200, 584);
    const bool flat = chance(0.2);
    for (auto* v : {&t.v0, &t.v1, &t.v2}) {
      const double x = std::clamp(cx + uniform(-size, size), -1000.0, 1000.0);
      const double y = std::clamp(cy + uniform(-size, size), -1000.0, 1000.0);
      v->x = hls::sint<C::coord_bits, V>(std::lround(x * 64));
      v->y = hls::sint<C::coord_bits, V>(std::lround(y * 64));
      const double q = flat ? q_flat : uniform(0.01, 1.0);
      v->a[r::attr_colour_q] = hls::sint<r::attribute_width, V>(std::lround(q * (1 << 24)));
      for (int c = r::attr_red; c <= r::attr_blue; ++c) {
        v->a[c] = hls::sint<r::attribute_width, V>(std::lround(uniform(0, 255 * 256)));
      }
      v->a[r::attr_s] = hls::sint<r::attribute_width, V>(std::lround(uniform(-3000, 3000) * q * 256));
      v->a[r::attr_t] = hls::sint<r::attribute_width, V>(std::lround(uniform(-3000, 3000) * q * 256));
    }
    if (chance(0.7)) {
      t.shading.textured = hls::uint<1, V>(1);
      auto& d = t.shading.texture;
      d.base = hls::uint<r::texture_word_bits, V>(word(rng) % 6000);
      d.log2_width = hls::uint<4, V>(chance(0.9) ? word(rng) % 8 : word(rng) % 16);
      d.log2_height = hls::uint<4, V>(chance(0.9) ? word(rng) % 8 : word(rng) % 16);
      d.clamp_u = hls::uint<1, V>(word(rng) % 2);
      d.clamp_v = hls::uint<1, V>(word(rng) % 2);
      d.bilinear = hls::uint<1, V>(word(rng) % 2);
    }
    job.triangles.push_back(t);
  }
  return job;
}

}  // namespace

TEST(ColourCsim, RandomFramesAreThoseOfThePerPixelSpecification) {
  std::mt19937 rng(11);
  r::colour_csim<C> sim;
  per_pixel_csim spec;
  std::vector<std::uint32_t> got, want;
  long long untextured = 0, textured = 0, failed = 0;
  // 40 frames: past two real clears of the depth buffer's tags (15 frames a clear); sampled,
  // 16: past one.
  const int frames = frame_sample == 1 ? 40 : 16;
  for (int f = 0; f < frames; ++f) {
    const auto job = random_job(rng);
    const auto n = sim.render(job, got);
    const auto m = spec.render(job, want);
    const std::string where = "random frame " + std::to_string(f);
    expect_same_counts(n, m, where);
    ASSERT_TRUE(got == want) << where << ": the C-sim's frame is not the per-pixel specification's";
    untextured += m.passed - m.textured;
    textured += m.textured;
    failed += m.fragments - m.passed;
  }
  std::printf("[ gv csim ] random frames: %lld pixels written untextured, %lld textured, %lld failed the depth test\n", untextured,
              textured, failed);
  EXPECT_GT(untextured, 10000);
  EXPECT_GT(textured, 10000);
  EXPECT_GT(failed, 10000);
}

namespace {

std::vector<std::uint64_t> leaves_of(const r::triangle_record<C, hls::value_domain>& t) {
  std::vector<std::uint64_t> out;
  hls::for_each_leaf_value(t, [&](const auto& leaf) { out.push_back(static_cast<std::uint64_t>(leaf.to_bits())); });
  return out;
}

}  // namespace

// The C-sim runs setup_step() for each step with the step's number a constant; the record
// must be run_setup()'s, every field, on the plot's triangles and on random ones.
TEST(ColourCsim, SetupIsRunSetup) {
  const auto s = h::builtin_gv_plot();
  const auto textures = h::place_gv_textures(s);
  std::vector<r::input_triangle<C, hls::value_domain>> triangles;
  for (int f = 0; f < s.frames; f += 10) {
    const auto window = h::project_lit(s, h::light_gv_frame(s, f, C::width, C::height), C::width, C::height, 256);
    h::gv_quantise_stats q;
    const auto job = h::to_fixed_gv(s, window, textures, q, true);
    triangles.insert(triangles.end(), job.triangles.begin(), job.triangles.end());
  }
  std::mt19937 rng(5);
  for (int k = 0; k < 20; ++k) {
    const auto job = random_job(rng);
    triangles.insert(triangles.end(), job.triangles.begin(), job.triangles.end());
  }
  long long valid = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto want = r::run_setup<C>(triangles[i]);
    ASSERT_EQ(leaves_of(r::colour_csim<C>::setup(triangles[i])), leaves_of(want)) << "triangle " << i;
    valid += static_cast<bool>(want.valid);
  }
  EXPECT_GT(valid, 50000);
  EXPECT_LT(valid, static_cast<long long>(triangles.size()));
}

// The C-sim runs outside tracing: with a builder active it says so instead of recording.
TEST(ColourCsim, RefusesToRunWhileTracing) {
  std::mt19937 rng(2);
  const auto job = random_job(rng);
  r::colour_csim<C> sim;
  std::vector<std::uint32_t> frame;
  hls::net::module m;
  hls::net::builder b(m);
  try {
    sim.render(job, frame);
    FAIL() << "the C-sim ran while tracing";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("outside tracing"), std::string::npos) << e.what();
  }
}
