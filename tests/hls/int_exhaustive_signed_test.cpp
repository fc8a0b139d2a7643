// Every operator, every operand pair, signed left operand of 1 to 8 bits.
#include "tests/hls/int_exhaustive.hpp"

TEST(IntExhaustive, SignedLeftOperand) {
  tailor::test::check_all<true>(std::make_integer_sequence<int, 8>{});
}
