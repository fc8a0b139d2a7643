// Every operator, every operand pair, unsigned left operand of 1 to 8 bits.
#include "tests/hls/int_exhaustive.hpp"

TEST(IntExhaustive, UnsignedLeftOperand) {
  tailor::test::check_all<false>(std::make_integer_sequence<int, 8>{});
}
