// Must not compile: a product wider than 128 bits.
#include "hls/types.hpp"
int main() { auto p = hls::uint<100>() * hls::uint<40>(); (void)p; }
