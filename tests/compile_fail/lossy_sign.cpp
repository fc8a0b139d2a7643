// Must not compile: an implicit conversion from signed to unsigned.
#include "hls/types.hpp"
int main() { hls::sint<8> a; hls::uint<16> b = a; (void)b; }
