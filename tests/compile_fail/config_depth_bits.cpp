// Must not compile: a depth buffer of 20 bits (16 or 24 only).
#include "raster/config.hpp"
namespace r = tailor::raster;
constexpr r::configuration bad = [] { auto k = r::gv_spec; k.depth_bits = 20; return k; }();
int main() { return r::configured<bad>::width; }
