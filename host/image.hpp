// Frames as images: 16-bit greyscale PNG (grey14 values as they are) and 8-bit RGB PNG, read
// and write.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tailor::host {

struct grey_image {
  int width = 0, height = 0;
  std::vector<std::uint16_t> pixels;  // row-major
  std::uint16_t& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  std::uint16_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
};

// A gv frame: 8 bits a component, R G B per pixel.
struct rgb_image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, three bytes a pixel
  std::uint8_t* at(int x, int y) { return &pixels[3 * (static_cast<std::size_t>(y) * width + x)]; }
  const std::uint8_t* at(int x, int y) const { return &pixels[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

// Writes a 16-bit PNG. scale multiplies the values (4 maps grey14 onto the 16-bit range for
// viewing; 1 keeps the raw values). Throws std::runtime_error naming the file.
void write_png16(const std::string& path, const grey_image& image, int scale = 1);
grey_image read_png16(const std::string& path);

// 8-bit RGB PNG. Throws std::runtime_error naming the file; reading needs 3 or 4 channels
// (alpha is dropped).
void write_png_rgb(const std::string& path, const rgb_image& image);
rgb_image read_png_rgb(const std::string& path);

// Peak signal-to-noise ratio in dB for values up to `peak`; infinity for equal images.
double psnr(const grey_image& a, const grey_image& b, double peak = 16383);
// Over all three components, peak 255.
double psnr(const rgb_image& a, const rgb_image& b);

}  // namespace tailor::host
