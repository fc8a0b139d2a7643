// Must not compile: a constant too large for its type.
#include "hls/types.hpp"
using namespace hls::literals;
int main() { hls::uint<8> a = 300_c; (void)a; }
