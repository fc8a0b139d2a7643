// Must not compile: an implicit conversion to a narrower type.
#include "hls/types.hpp"
int main() { hls::uint<8> a; hls::uint<4> b = a; (void)b; }
