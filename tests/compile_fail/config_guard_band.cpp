// Must not compile: a 512-pixel frame with a 256-pixel guard band.
#include "raster/config.hpp"
namespace r = tailor::raster;
constexpr r::configuration bad = [] { auto k = r::gv_spec; k.guard_bits = 8; return k; }();
int main() { return r::configured<bad>::width; }
