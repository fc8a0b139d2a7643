// The valid/ready streams of a block, found from its port names, so that stimulus can drive
// each one as a stream: valid and data into the block, ready for a stream out of it.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tb/view.hpp"

namespace tailor::tb {

// A stream <name> is a 1-bit port <name>_valid; its data are the ports <name>_data and
// <name>_data_* (struct fields, array elements) of the same direction, and its ready a 1-bit
// port <name>_ready of the other direction, if there is one. That is what hls::stream_in and
// hls::stream_out declare (a stream_in's ready is an output, a stream_out's an input).
struct stream {
  std::string name;
  bool into_block = true;            // valid and data are inputs, ready an output
  std::size_t valid = 0;             // index among the block's inputs (into_block) or outputs
  std::vector<std::size_t> data;     // indices, the same side as valid
  std::optional<std::size_t> ready;  // index on the other side
};

std::vector<stream> find_streams(const std::vector<port_info>& inputs, const std::vector<port_info>& outputs);

}  // namespace tailor::tb
