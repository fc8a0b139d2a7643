// Must not compile: depth is 16 or 24 bits.
#include "raster/depth_test.hpp"
int main() { return tailor::raster::depth_format<20, 8>::pixels_per_word; }
