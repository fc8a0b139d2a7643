// Must not compile: behaviour() is what a block's author writes, not the cycle model's entry
// point (tick() is); calling it from outside is an error.
#include "hls/hls.hpp"
#include "tests/support/small_blocks.hpp"
int main() {
  tailor::test::two_slices<hls::value_domain> b;
  b.behaviour();
}
