// GL colours as the driver sends them to the gv frame: scaled by 248/255, so that the
// pipeline's rounding of an 8-bit channel c to 5 bits, (c + 4) / 8, gives GL's nearest RGB555
// level, c 31 / 255 rounded (docs/gl.md, "Rasterisation rules").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tailor::gl {

// A full channel (255) is sent as 248: 31 steps of 8.
inline constexpr int frame_channel_full = 248;
inline constexpr double frame_colour_scale = frame_channel_full / 255.0;

// A colour component in [0, 1] (clamped) as the 8-bit channel the pipeline takes: the clear colour.
inline int frame_channel(double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255 * frame_colour_scale)); }

// An 8-bit texel channel, scaled alike.
inline std::uint8_t frame_channel(std::uint8_t c) { return static_cast<std::uint8_t>((c * frame_channel_full + 127) / 255); }

}  // namespace tailor::gl
