// Configurations of the span-buffer rasteriser: frame size, pixel format, datapath widths,
// parallelism. A configuration is a type, so widths are compile-time and checked.
#pragma once

#include "hls/ram.hpp"

namespace tailor::raster {

// The infrared case study of Styles & Luk: 128x128 grey14, 9 interpolation fraction bits,
// six pixels a cycle across three banks, span-buffer hidden-surface removal.
struct ir_config {
  static constexpr const char* name = "ir";
  static constexpr int width = 128;
  static constexpr int height = 128;
  static constexpr int subpixel_bits = 6;   // vertex coordinates: 1/64 pixel
  static constexpr int guard_bits = 9;      // vertex coordinates span [-256, 256) pixels
  static constexpr int frac_bits = 9;       // fraction bits of every interpolated attribute
  static constexpr int pixel_bits = 14;     // grey14
  static constexpr int lanes = 6;           // pixels filled per cycle (2 per bank word, 3 banks)
  static constexpr int db_entries = 64;     // visible spans per line in the span database
  static constexpr int insert_units = 8;    // span insertion units, lines interleaved
  static constexpr int triangle_bits = 10;  // triangle ids; the largest id is the background
  static constexpr int max_triangles = (1 << triangle_bits) - 1;

  // Derived widths.
  static constexpr int x_bits = hls::clog2(width);
  static constexpr int y_bits = hls::clog2(height);
  static constexpr int coord_bits = 1 + guard_bits + subpixel_bits;  // signed sub-pixel coordinate
  static constexpr int groups_per_line = (width + lanes - 1) / lanes;
};

// Fixed-point formats shared by every stage (raw integer widths and their fraction bits).
template <class C>
struct formats {
  static constexpr int S = C::subpixel_bits;
  static constexpr int F = C::frac_bits;
  static constexpr int coord = C::coord_bits;  // vertex x, y: sint, S fraction bits
  static constexpr int depth = 24;             // q = near/w: uint, 24 fraction bits
  static constexpr int uv = 18, uv_frac = 8;   // texel coordinates: sint, 8 fraction bits
  static constexpr int r = 18, r_frac = 12;    // heat offset components: sint, 12 fraction bits
  static constexpr int weight_frac = 24;       // barycentric gradients per pixel
  static constexpr int gradient = 34;          // attribute gradients per pixel: sint, F fraction bits
  static constexpr int plane = 52;             // attribute values at pixel (0, 0): sint, F fraction bits
  static constexpr int edge_frac = 16;         // edge x: sub-pixels with 16 more fraction bits
  static constexpr int edge_x = coord + edge_frac + 2;
  static constexpr int slope = 40;             // edge x step per line (same units)
  static constexpr int recip_frac = 30;        // reciprocal mantissa: (0.5, 1], 30 fraction bits
};

}  // namespace tailor::raster
