// The generator command line, reusable with any block catalogue (tests add their own blocks).
#pragma once

#include "hls/registry.hpp"

namespace tailor {

int run_generator(int argc, char** argv, const hls::registry& catalogue);

}  // namespace tailor
