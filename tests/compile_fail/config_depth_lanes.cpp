// Must not compile: a depth buffer with six lanes (its bank gives one word of pixels a cycle).
#include "raster/config.hpp"
namespace r = tailor::raster;
constexpr r::configuration bad = [] { auto k = r::gv_spec; k.lanes = 6; return k; }();
int main() { return r::configured<bad>::width; }
