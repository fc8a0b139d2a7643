// Registers the example blocks (FSM, FIFO, MAC, divider) with the generator's catalogue.
#pragma once

#include "hls/registry.hpp"

namespace tailor::examples {

void register_blocks(hls::registry& r);

}  // namespace tailor::examples
