// An independent floating-point renderer of the infrared model (docs/ir-model.md): exact
// pixel-centre coverage and a depth buffer instead of spans, double precision throughout.
// It shares no datapath code with the bit-accurate pipeline; PSNR against it measures the
// fixed-point arithmetic.
#pragma once

#include "host/geometry.hpp"
#include "host/image.hpp"

namespace tailor::reference {

host::grey_image render(const host::scene& s, const host::frame_geometry& g, int width = 128, int height = 128);

}  // namespace tailor::reference
