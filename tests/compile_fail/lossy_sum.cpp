// Must not compile: a sum (9 bits) stored back into 8 bits without a policy.
#include "hls/types.hpp"
int main() { hls::uint<8> a, b; a = a + b; }
