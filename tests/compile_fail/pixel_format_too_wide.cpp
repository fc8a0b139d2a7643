// Must not compile: an RGBA pixel of 36 bits does not fit a 32-bit bank word.
#include "raster/pixel_format.hpp"
int main() { return tailor::raster::rgba_format<9, 9, 9, 9>::pixels_per_word; }
