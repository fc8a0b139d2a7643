// Must not compile: an implicit fixed-point conversion that drops fraction bits.
#include "hls/types.hpp"
int main() { hls::sfixed<16, 8> a; hls::sfixed<12, 8> b = a; (void)b; }
