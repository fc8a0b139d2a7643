// Must not compile: a narrowing construction without a policy; the message names the rule.
#include "hls/types.hpp"
int main() { hls::uint<8> a; hls::uint<4> b(a); (void)b; }
