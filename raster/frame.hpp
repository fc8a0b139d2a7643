// One frame's work for the rasteriser (what the host prepares) and what it reports.
#pragma once

#include <cstdint>
#include <vector>

#include "raster/shade.hpp"

namespace tailor::raster {

template <class C>
struct frame_job {
  std::vector<input_triangle<C, hls::value_domain>> triangles;
  frame_constants<C, hls::value_domain> constants;
  std::vector<std::uint32_t> texture_words;  // bank M0 from word `texture_base`: four texels a word
  std::uint32_t texture_base = 0;
};

// Counts of one frame, the same in every view.
struct raster_counts {
  long long triangles = 0;         // entering setup
  long long valid_triangles = 0;   // with area and a line on screen
  long long spans = 0;             // generated (one per triangle and line)
  long long spans_dropped = 0;     // span database full: the documented policy drops the span
  long long db_peak = 0;           // most entries in one line's database
  long long visible_spans = 0;     // entries filled, background included
  long long pixels = 0;            // pixels written (each exactly once)
  long long textured_pixels = 0;
  long long background_pixels = 0;
  raster_counts& operator+=(const raster_counts& o) {
    triangles += o.triangles;
    valid_triangles += o.valid_triangles;
    spans += o.spans;
    spans_dropped += o.spans_dropped;
    db_peak = std::max(db_peak, o.db_peak);
    visible_spans += o.visible_spans;
    pixels += o.pixels;
    textured_pixels += o.textured_pixels;
    background_pixels += o.background_pixels;
    return *this;
  }
  bool operator==(const raster_counts&) const = default;
};

}  // namespace tailor::raster
