// Registers the board blocks (UART receiver, the iCEBreaker board core) with the catalogue.
#pragma once

#include "hls/registry.hpp"

namespace tailor::board {

void register_blocks(hls::registry& r);

}  // namespace tailor::board
