// Must not compile: a 2048x2048 RGBA8888 frame is 4M words, more than its one 512K-word bank.
#include "raster/config.hpp"
namespace r = tailor::raster;
constexpr r::configuration bad = [] {
  auto k = r::gv_spec;
  k.width = k.height = 2048;
  k.guard_bits = 11;
  k.pixel = r::rgba8888_pixels;
  k.lanes = 1;
  return k;
}();
int main() { return r::configured<bad>::width; }
