// What a fuzz target defines and may call: libFuzzer's entry point, its built-in seeds, and
// outcomes that the engine (fuzz_engine.cpp) tallies and prints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

// One input; returns 0. A finding is a sanitizer report, a crash, an abort, an exception that
// escapes, or a call of tailor::fuzz::fail().
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace tailor::fuzz {

// Seeds that are made in code (from the same calls as the tests), beside the seed folders.
std::vector<std::string> builtin_seeds();

// Counts an outcome of the current input ("parsed", "rejected: ..."): the engine prints the
// tally, which shows what the runs reached.
void note(std::string_view outcome);

// A property of the target is broken: prints the message and aborts (the input is saved).
[[noreturn]] void fail(const std::string& message);

}  // namespace tailor::fuzz
