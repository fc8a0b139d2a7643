// Must not compile: ?: on a traced comparison.
#include "hls/types.hpp"
int main() {
  hls::uint<8, hls::traced_domain> a, b;
  auto m = (a < b) ? a : b;
  (void)m;
}
