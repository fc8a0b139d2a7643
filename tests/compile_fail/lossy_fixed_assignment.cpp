// Must not compile: a fixed-point assignment that drops fraction bits; the message names the rule.
#include "hls/types.hpp"
int main() { hls::sfixed<16, 8> a; hls::sfixed<12, 8> b; b = a; (void)b; }
