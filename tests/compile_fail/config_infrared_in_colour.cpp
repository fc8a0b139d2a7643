// Must not compile: infrared shading makes sensor counts, so an RGB frame is refused.
#include "raster/config.hpp"
namespace r = tailor::raster;
constexpr r::configuration bad = [] { auto k = r::ir_spec; k.pixel = r::rgb565_pixels; return k; }();
int main() { return r::configured<bad>::width; }
