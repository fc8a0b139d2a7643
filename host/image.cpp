// PNG input and output through OpenImageIO, and PSNR.
#include "host/image.hpp"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tailor::host {

void write_png16(const std::string& path, const grey_image& image, int scale) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  OIIO::ImageSpec spec(image.width, image.height, 1, OIIO::TypeDesc::UINT16);
  std::vector<std::uint16_t> scaled(image.pixels.size());
  for (std::size_t i = 0; i < scaled.size(); ++i) {
    scaled[i] = static_cast<std::uint16_t>(std::min<int>(65535, image.pixels[i] * scale));
  }
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT16, scaled.data()) || !out->close()) {
    throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  }
}

grey_image read_png16(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
  grey_image g;
  g.width = in->spec().width;
  g.height = in->spec().height;
  g.pixels.resize(static_cast<std::size_t>(g.width) * g.height);
  if (!in->read_image(0, 0, 0, 1, OIIO::TypeDesc::UINT16, g.pixels.data())) {
    throw std::runtime_error("cannot decode " + path + ": " + in->geterror());
  }
  return g;
}

void write_png_rgb(const std::string& path, const rgb_image& image) {
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw std::runtime_error("cannot write " + path + ": " + OIIO::geterror());
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data()) || !out->close()) {
    throw std::runtime_error("cannot write " + path + ": " + out->geterror());
  }
}

rgb_image read_png_rgb(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + OIIO::geterror());
  if (in->spec().nchannels < 3) throw std::runtime_error("cannot read " + path + " as RGB: it has fewer than 3 channels");
  rgb_image g;
  g.width = in->spec().width;
  g.height = in->spec().height;
  g.pixels.resize(3 * static_cast<std::size_t>(g.width) * g.height);
  if (!in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, g.pixels.data())) {
    throw std::runtime_error("cannot decode " + path + ": " + in->geterror());
  }
  return g;
}

namespace {
// Over every sample of two images of one size (grey values, or RGB channels).
template <class Image>
double psnr_of(const Image& a, const Image& b, double peak) {
  if (a.width != b.width || a.height != b.height) throw std::invalid_argument("psnr: images differ in size");
  double sum = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const double d = static_cast<double>(a.pixels[i]) - b.pixels[i];
    sum += d * d;
  }
  if (sum == 0) return std::numeric_limits<double>::infinity();
  const double mse = sum / static_cast<double>(a.pixels.size());
  return 10 * std::log10(peak * peak / mse);
}
}  // namespace

double psnr(const rgb_image& a, const rgb_image& b) { return psnr_of(a, b, 255.0); }

double psnr(const grey_image& a, const grey_image& b, double peak) { return psnr_of(a, b, peak); }

}  // namespace tailor::host
