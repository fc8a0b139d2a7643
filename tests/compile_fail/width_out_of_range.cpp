// Must not compile: a 129-bit integer.
#include "hls/types.hpp"
int main() { hls::uint<129> x; (void)x; }
