// Compares a GL test image with llvmpipe's and softpipe's: PSNRs, differing pixels, a diff image, a JSON line.
//
// Passes when PSNR(ours, llvmpipe) >= min(PSNR(softpipe, llvmpipe), --psnr): as close to llvmpipe
// as softpipe is, or at least --psnr dB, whichever bar is lower. Exit 0 pass, 1 miss, 2 bad input.
// `gl_compare --table <folder>` prints the folder's JSON results as a markdown table instead.
#include <CLI/CLI.hpp>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // top row first
};

std::optional<Image> read_rgb(const std::string& path) {
  OIIO::ImageBuf buf(path);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::UINT8) || buf.nchannels() < 3) {
    std::fprintf(stderr, "gl_compare: cannot read %s: %s\n", path.c_str(), buf.geterror().c_str());
    return std::nullopt;
  }
  Image image;
  image.width = buf.spec().width;
  image.height = buf.spec().height;
  image.rgb.resize(std::size_t(image.width) * image.height * 3);
  OIIO::ROI roi = buf.roi();
  roi.chbegin = 0;
  roi.chend = 3;
  buf.get_pixels(roi, OIIO::TypeDesc::UINT8, image.rgb.data());
  return image;
}

struct Distance {
  double psnr = std::numeric_limits<double>::infinity();  // infinite when identical
  long differing = 0;        // pixels where any channel differs
  long differing_large = 0;  // pixels where a channel differs by more than 16
  int max_difference = 0;
};

Distance distance(const Image& a, const Image& b) {
  Distance d;
  double squares = 0.0;
  for (std::size_t p = 0; p < a.rgb.size(); p += 3) {
    int largest = 0;
    for (int c = 0; c < 3; ++c) {
      int e = std::abs(int(a.rgb[p + c]) - int(b.rgb[p + c]));
      squares += double(e) * e;
      largest = std::max(largest, e);
    }
    d.differing += largest > 0;
    d.differing_large += largest > 16;
    d.max_difference = std::max(d.max_difference, largest);
  }
  if (squares > 0.0) d.psnr = 10.0 * std::log10(255.0 * 255.0 * double(a.rgb.size()) / squares);
  return d;
}

// The amplified absolute difference |a - b| * gain, clamped, as an 8-bit RGB image.
bool write_diff(const std::string& path, const Image& a, const Image& b, int gain) {
  std::vector<std::uint8_t> out(a.rgb.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = std::uint8_t(std::min(255, std::abs(int(a.rgb[i]) - int(b.rgb[i])) * gain));
  OIIO::ImageBuf buf(OIIO::ImageSpec(a.width, a.height, 3, OIIO::TypeDesc::UINT8), out.data());
  if (!buf.write(path)) {
    std::fprintf(stderr, "gl_compare: cannot write %s: %s\n", path.c_str(), buf.geterror().c_str());
    return false;
  }
  return true;
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string db(double v) {
  char text[32];
  std::snprintf(text, sizeof text, std::isfinite(v) ? "%.2f dB" : "identical", v);
  return text;
}

// Rounds each channel to the nearest of the 32 levels an RGB555 frame has, widened again to 8 bits
// by bit replication: the closest that the gv configuration's frame can come to an 8-bit image.
void quantise_rgb555(Image& image) {
  for (auto& v : image.rgb) {
    int level = (int(v) * 31 + 127) / 255;
    v = std::uint8_t((level << 3) | (level >> 2));
  }
}

// Every pixel as its Rec. 601 luma, rounded, in all three channels: what a grey configuration
// (ir) draws of a colour scene (the driver's weights, gl/ir_links.cpp).
void to_grey(Image& image) {
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    const auto l = std::uint8_t(std::lround(0.299 * image.rgb[i] + 0.587 * image.rgb[i + 1] + 0.114 * image.rgb[i + 2]));
    image.rgb[i] = image.rgb[i + 1] = image.rgb[i + 2] = l;
  }
}

// Prints the JSON lines of a results folder as a markdown table.
int table(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  std::printf("| test | ours | PSNR ours/llvmpipe | PSNR softpipe/llvmpipe | bar | pixels differing (ours, softpipe) | pass |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto cell = [](const nlohmann::json& v) { return v.is_null() ? std::string("identical") : db(v.get<double>()); };
  for (const auto& file : files) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(file));
    std::printf("| %s | %s | %s | %s | %s | %ld, %ld | %s |\n", j["name"].get<std::string>().c_str(),
                j["ours"].get<std::string>().c_str(), cell(j["psnr_ours_llvmpipe"]).c_str(),
                cell(j["psnr_softpipe_llvmpipe"]).c_str(), cell(j["bar_db"]).c_str(), j["differing_ours"].get<long>(),
                j["differing_softpipe"].get<long>(), j["pass"].get<bool>() ? "yes" : "NO");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compares a GL test image with Mesa's llvmpipe and softpipe images"};
  std::string name, ours_path, llvmpipe_path, softpipe_path, diff_path, json_path, ours_label = "ours";
  double psnr_bar = 40.0;
  int gain = 8;
  app.add_option("--name", name, "the test's name, for the report")->required();
  app.add_option("--ours", ours_path, "the image under test")->required();
  app.add_option("--llvmpipe", llvmpipe_path, "llvmpipe's image (the reference)")->required();
  app.add_option("--softpipe", softpipe_path, "softpipe's image (sets the bar)")->required();
  app.add_option("--psnr", psnr_bar, "an absolute bar in dB: passing it is enough (default 40)");
  app.add_option("--diff", diff_path, "write |ours - llvmpipe| * gain here (PNG or PPM by extension)");
  app.add_option("--gain", gain, "the diff image's amplification (default 8)");
  app.add_option("--json", json_path, "write the results to this file as one JSON line");
  app.add_option("--ours-label", ours_label, "what produced the image under test, for the report");
  bool rgb555 = false, report_only = false, grey = false;
  app.add_flag("--quantise-ours-rgb555", rgb555, "quantise the image under test to RGB555 first");
  app.add_flag("--report-only", report_only, "exit 0 whether or not the bar is met (a report)");
  app.add_flag("--grey", grey, "compare every image's luma (a grey configuration's frame against Mesa's colour)");
  if (argc > 1 && std::string(argv[1]) == "--table" && argc == 3) return table(argv[2]);
  CLI11_PARSE(app, argc, argv);

  auto ours = read_rgb(ours_path), llvmpipe = read_rgb(llvmpipe_path), softpipe = read_rgb(softpipe_path);
  if (!ours || !llvmpipe || !softpipe) return 2;
  if (rgb555) quantise_rgb555(*ours);
  if (grey) {
    for (Image* image : {&*ours, &*llvmpipe, &*softpipe}) to_grey(*image);
  }
  for (const Image* other : {&*ours, &*softpipe})
    if (other->width != llvmpipe->width || other->height != llvmpipe->height) {
      std::fprintf(stderr, "gl_compare: %s: the images' sizes differ (%dx%d against llvmpipe's %dx%d)\n", name.c_str(),
                   other->width, other->height, llvmpipe->width, llvmpipe->height);
      return 2;
    }
  Distance mine = distance(*ours, *llvmpipe), soft = distance(*softpipe, *llvmpipe);
  double bar = std::min(soft.psnr, psnr_bar);
  bool pass = mine.psnr >= bar;
  long pixels = long(llvmpipe->width) * llvmpipe->height;

  std::printf("%s (%dx%d, %ld pixels)\n", name.c_str(), llvmpipe->width, llvmpipe->height, pixels);
  std::printf("  %-8s vs llvmpipe: PSNR %-10s  %7ld pixels differ, %7ld by more than 16, max %d\n", ours_label.c_str(),
              db(mine.psnr).c_str(), mine.differing, mine.differing_large, mine.max_difference);
  std::printf("  softpipe vs llvmpipe: PSNR %-10s  %7ld pixels differ, %7ld by more than 16, max %d\n",
              db(soft.psnr).c_str(), soft.differing, soft.differing_large, soft.max_difference);
  std::printf("  bar: %s (min of softpipe's %s and --psnr %.2f dB): %s\n", db(bar).c_str(), db(soft.psnr).c_str(),
              psnr_bar, pass ? "pass" : "MISSED");

  bool wrote = diff_path.empty() || write_diff(diff_path, *ours, *llvmpipe, gain);
  if (!json_path.empty()) {
    nlohmann::json line = {{"name", name},
                           {"ours", ours_label},
                           {"grey", grey},
                           {"width", llvmpipe->width},
                           {"height", llvmpipe->height},
                           {"psnr_ours_llvmpipe", finite_or_null(mine.psnr)},
                           {"psnr_softpipe_llvmpipe", finite_or_null(soft.psnr)},
                           {"bar_db", finite_or_null(bar)},
                           {"psnr_option_db", psnr_bar},
                           {"differing_ours", mine.differing},
                           {"differing_ours_large", mine.differing_large},
                           {"max_difference_ours", mine.max_difference},
                           {"differing_softpipe", soft.differing},
                           {"differing_softpipe_large", soft.differing_large},
                           {"max_difference_softpipe", soft.max_difference},
                           {"pass", pass}};
    std::ofstream(json_path) << line.dump() << '\n';
  }
  return (pass || report_only) && wrote ? 0 : 1;
}
