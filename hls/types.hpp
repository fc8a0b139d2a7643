// The bit-accurate number types of both domains, without the block machinery.
#pragma once

#include "hls/bits.hpp"
#include "hls/control.hpp"
#include "hls/fixed.hpp"
#include "hls/int_fwd.hpp"
#include "hls/number_base.hpp"
#include "hls/operators.hpp"
#include "hls/resize.hpp"
#include "hls/traced_int.hpp"
#include "hls/value_int.hpp"
