// Must not compile: a traced value as a C++ condition.
#include "hls/types.hpp"
int main() {
  hls::uint<1, hls::traced_domain> c;
  if (c) return 1;
  return 0;
}
