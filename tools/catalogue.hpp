// Every block the generator knows: the examples, and the pipeline blocks as they are added.
#pragma once

#include "hls/registry.hpp"

namespace tailor {

void register_all_blocks(hls::registry& r);

// The configurations with a shading unit of their own (tailor_shading_unit() in CMake writes it).
void register_shading_units(hls::registry& r);

}  // namespace tailor
