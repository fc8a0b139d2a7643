// Must not compile: a 0-bit integer.
#include "hls/types.hpp"
int main() { hls::sint<0> x; (void)x; }
