// Frames as images: 16-bit greyscale PNG (grey14 values as they are), read and write.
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

// Writes a 16-bit PNG. scale multiplies the values (4 maps grey14 onto the 16-bit range for
// viewing; 1 keeps the raw values). Throws std::runtime_error naming the file.
void write_png16(const std::string& path, const grey_image& image, int scale = 1);
grey_image read_png16(const std::string& path);

// Peak signal-to-noise ratio in dB for values up to `peak`; infinity for equal images.
double psnr(const grey_image& a, const grey_image& b, double peak = 16383);

}  // namespace tailor::host
