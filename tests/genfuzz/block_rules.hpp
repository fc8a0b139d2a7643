// The result types of hls operators (docs/hls.md), as the random-block generator models them.
#pragma once

#include <optional>
#include <string>

#include "tests/genfuzz/block_gen.hpp"

namespace genfuzz {

// The type of a constant operand (N_c takes the smallest type that holds N).
ty const_type(const operand& c);

// The type a def statement produces from operands of the given types, or nullopt when the
// library would not compile it (a width over 128 bits, a slice out of range, an operand of
// the wrong kind). One function serves generation and re-typing after shrinking.
std::optional<ty> result_type(const stmt& s, const std::vector<ty>& operand_types);

// Whether resize<to, q, ...>(from) keeps every intermediate width within 128 bits.
bool resize_ok(const ty& from, const ty& to, int q);

// Implicit, lossless conversion (what an assignment accepts without a policy).
bool implicit_ok(const ty& from, const ty& to);

// C++ spellings: in the block's domain ("uint<8>", "sfixed<12, 3>") and the value domain.
std::string type_text(const ty& t);
std::string value_type_text(const ty& t);

}  // namespace genfuzz
