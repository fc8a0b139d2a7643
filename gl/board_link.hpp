// The driver's side of the board: the one interface through which the GL driver reaches a
// configuration's pipeline, whichever view runs it (the untimed C-sim, the cycle model, the
// Verilated RTL) and, later, a system model of the board.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "raster/colour_csim.hpp"

namespace tailor::gl {

using gv = raster::gv_config;

// What batches cost on the board.
struct batch_result {
  std::uint64_t cycles = 0;  // device cycles; 0 in an untimed view
  std::map<std::string, std::uint64_t> status;
  long long command_words = 0;

  batch_result& operator+=(const batch_result& other) {
    cycles += other.cycles;
    for (const auto& [name, value] : other.status) status[name] += value;
    command_words += other.command_words;
    return *this;
  }
};

// The commands reach the board in the order they are given: a view may carry one out after
// returning (the C-sim draws on a thread of its own, overlapped with the host's next
// triangles as the board's FPGA is), and waits for them all where the host reads the board.
class board_link {
 public:
  virtual ~board_link() = default;
  virtual std::string view() const = 0;
  // Words of the texture bank from `first` (a DMA transfer from the host).
  virtual void write_texture_words(std::uint32_t first, std::span<const std::uint32_t> words) = 0;
  // Starts a frame: the colour bank to the background and/or a new depth frame.
  virtual void clear(bool colour, const std::array<int, 3>& background, bool depth) = 0;
  // Draws triangles over the frame with one depth test; `triangles` is left valid but with
  // unspecified contents (the link may keep the storage and hand back another).
  virtual void draw(std::vector<raster::input_triangle<gv, hls::value_domain>>& triangles, raster::depth_func depth,
                    bool depth_write) = 0;
  // How many triangles of a batch the view takes at a time, drawing each part as it comes; 0:
  // the whole batch in one draw (the hardware views draw a frame as one list).
  virtual std::size_t part_size() const { return 0; }
  // Waits for every draw sent, and returns their costs since the last call.
  virtual batch_result drawn() = 0;
  // The colour bank's words (gv::width x gv::height, two pixels a word), after every draw.
  virtual const std::vector<std::uint32_t>& frame() = 0;
  // The depth buffer's values for pixel (x, y), row by row, if the view can read them (the
  // hardware keeps the frame tags on chip, out of the host's reach).
  virtual bool depth(int width, int height, std::vector<std::uint16_t>& out) = 0;
};

// The texture bank's words that the driver's texture cache may use; the rest of the bank
// holds the triangle list (docs/gl.md, "The board").
inline constexpr std::uint32_t texture_region_words = 1u << 18;

// A board link for a view by name: "csim", "cycle" or "rtl"; throws for another name. With
// `overlap`, the C-sim draws on a thread of its own (the same bits either way).
std::unique_ptr<board_link> make_board_link(const std::string& view, bool overlap = true);

}  // namespace tailor::gl
