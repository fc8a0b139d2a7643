// Tailor's HLS core: bit-accurate types and blocks, simulated natively and traced to Verilog.
#pragma once

#include "hls/assign_changed.hpp"
#include "hls/block.hpp"
#include "hls/element.hpp"
#include "hls/instance.hpp"
#include "hls/name.hpp"
#include "hls/pipeline.hpp"
#include "hls/ports.hpp"
#include "hls/ram.hpp"
#include "hls/reg.hpp"
#include "hls/state_enum.hpp"
#include "hls/trace.hpp"
#include "hls/types.hpp"
