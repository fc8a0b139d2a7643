// The edge map that the trace-pc callback (coverage.cpp) fills while a fuzz input runs.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tailor::fuzz {

inline constexpr std::size_t edge_map_size = 1 << 16;
extern std::uint8_t edge_counts[edge_map_size];  // hits of each hashed edge since reset_edges()
void reset_edges();

}  // namespace tailor::fuzz
