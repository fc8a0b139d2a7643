// GL colours as the driver sends them to a colour frame of N-bit channels: scaled by
// (2^N - 1) 2^(8-N) / 255 (248/255 for RGB555, 1 for 8-bit channels), so that the pipeline's
// rounding of an 8-bit channel c to N bits gives GL's nearest N-bit level (docs/gl.md,
// "Rasterisation rules").
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tailor::gl {

// A full channel (255) as sent to a frame of `bits`-bit channels: 2^bits - 1 steps of
// 2^(8 - bits) (5 bits: 31 steps of 8, 248).
constexpr int frame_channel_full(int bits) { return ((1 << bits) - 1) << (8 - bits); }
constexpr double frame_colour_scale(int bits) { return frame_channel_full(bits) / 255.0; }

// A colour component in [0, 1] (clamped) as the 8-bit channel the pipeline takes: the clear colour.
inline int frame_channel(double v, int bits) {
  return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * frame_channel_full(bits)));
}

// An 8-bit texel channel, scaled alike.
inline std::uint8_t frame_channel(std::uint8_t c, int bits) {
  return static_cast<std::uint8_t>((c * frame_channel_full(bits) + 127) / 255);
}

}  // namespace tailor::gl
