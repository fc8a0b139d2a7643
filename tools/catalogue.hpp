// Every block the generator knows: the examples, and the pipeline blocks as they are added.
#pragma once

#include "hls/registry.hpp"

namespace tailor {

void register_all_blocks(hls::registry& r);

}  // namespace tailor
