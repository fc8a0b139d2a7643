// The driver's side of the board: the one interface through which the GL driver reaches a
// configuration's pipeline (gv, ir), whichever view runs it (the untimed C-sim, the cycle
// model, the Verilated RTL) and, later, a system model of the board.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "gl/once_warnings.hpp"
#include "host/gv_geometry.hpp"
#include "host/gv_to_fixed.hpp"
#include "raster/depth_test.hpp"

namespace tailor::gl {

// What batches cost on the board.
struct batch_result {
  std::uint64_t cycles = 0;  // device cycles; 0 in an untimed view
  std::map<std::string, std::uint64_t> status;
  long long command_words = 0;
  std::string limiting_stage;  // fill or setup, where the view is timed and the top tells

  batch_result& operator+=(const batch_result& other) {
    cycles += other.cycles;
    for (const auto& [name, value] : other.status) status[name] += value;
    command_words += other.command_words;
    if (!other.limiting_stage.empty()) limiting_stage = other.limiting_stage;
    return *this;
  }
};

// What the driver and the GL state must know of the configuration behind a link.
struct link_configuration {
  const char* name = "";
  std::string purpose;
  int width = 0, height = 0;  // the frame: the largest OSMesa buffer
  int subpixel_bits = 0;
  int channel_bits = 0;       // bits of each colour channel the frame reads back as (GL_RED_BITS)
  bool depth_buffer = false;  // false: a span buffer, which resolves a frame's whole list at once
  bool grey = false;          // grey pixels: GL colours are drawn as their luminance
  bool perspective_texture = false;  // false: u and v interpolated in the window (affine)
  bool bilinear = false, clamp = false;  // texture filters and wraps beyond nearest and repeat
  int max_texture_side = 0;
  bool whole_frame = false;  // a frame is drawn as one list after a colour clear (span buffer)
  std::size_t batch_limit = 0;             // triangles a batch (whole_frame: a frame) holds
  std::uint32_t texture_region_words = 0;  // the texture bank's words the texture cache may use
  int triangle_words = 0;                  // command words a triangle takes in the bank
  // GL colours are sent times this (gv: 248/255, so that the pipeline's rounding of a channel
  // to 5 bits gives GL's nearest level; docs/gl.md, "Rasterisation rules").
  double colour_scale = 1;
};

// The frame as the board holds it: row by row, `pixels_per_word` pixels a word, each in a
// slot of `slot_bits` bits from the low end. A slot of at most 16 bits is read through
// `widened`, its 8-bit RGB for every slot value; a 32-bit slot holds 8-bit channels as they
// are, red, green and blue at bits channel_shift[0], [1] and [2] up.
struct frame_words {
  const std::vector<std::uint32_t>* words = nullptr;
  int row_words = 0;
  int pixels_per_word = 2, slot_bits = 16;
  const std::vector<std::array<std::uint8_t, 3>>* widened = nullptr;
  std::array<int, 3> channel_shift{};

  std::uint32_t slot_mask() const { return slot_bits >= 32 ? ~0u : (1u << slot_bits) - 1; }
  std::array<std::uint8_t, 3> of_slot(std::uint32_t slot) const {
    if (widened != nullptr) return (*widened)[slot];
    return {static_cast<std::uint8_t>(slot >> channel_shift[0]), static_cast<std::uint8_t>(slot >> channel_shift[1]),
            static_cast<std::uint8_t>(slot >> channel_shift[2])};
  }
  std::array<std::uint8_t, 3> pixel(const std::uint32_t* row, int x) const {
    return of_slot(static_cast<std::uint32_t>(std::uint64_t{row[x / pixels_per_word]} >> (x % pixels_per_word * slot_bits)) & slot_mask());
  }
  const std::uint32_t* row(int frame_row) const { return &(*words)[static_cast<std::size_t>(frame_row) * row_words]; }
};

// Where a texture is in the texture bank: its first word and its size in texels.
using texture_place = host::gv_texture_ref;

// What quantising the driver's triangles dropped, counted.
struct quantise_counts {
  long long degenerate = 0;  // no area on the sub-pixel grid
  long long no_pixel = 0;    // no pixel centre in its bounds
  long long over_limit = 0;  // past the configuration's triangles a frame (whole_frame links)
};

// The commands reach the board in the order they are given: a view may carry one out after
// returning (the gv C-sim draws on a thread of its own, overlapped with the host's next
// triangles as the board's FPGA is), and waits for them all where the host reads the board.
class board_link {
 public:
  virtual ~board_link() = default;
  virtual const link_configuration& configuration() const = 0;
  virtual std::string view() const = 0;
  // Bank words a texture of these texels takes.
  virtual std::uint32_t texture_words(int width, int height) const = 0;
  // A texture's RGBA texels (row-major), in the configuration's texel format, from word
  // `first` of the texture region (a DMA transfer from the host); returns the words written.
  virtual std::uint32_t write_texture(std::uint32_t first, const std::uint8_t* rgba, int width, int height) = 0;
  // Starts a frame (the colour bank to the background, GL's clear colour in [0, 1]) and/or a
  // new depth frame.
  virtual void clear(bool colour, const std::array<double, 3>& background, bool depth) = 0;
  // One window triangle quantised into the configuration's formats, onto the list the next
  // draw() sends; false (and counted) when it is not sent.
  virtual bool add(const host::window_triangle& t, const texture_place* texture, quantise_counts& counts) = 0;
  // Draws the triangles added since the last draw, with one depth test.
  virtual void draw(raster::depth_func depth, bool depth_write) = 0;
  // How many triangles of a batch the view takes at a time, drawing each part as it comes; 0:
  // the whole batch in one draw.
  virtual std::size_t part_size() const { return 0; }
  // Waits for every draw sent, and returns their costs since the last call.
  virtual batch_result drawn() = 0;
  // The frame, after every draw.
  virtual frame_words frame() = 0;
  // The depth buffer's values for pixel (x, y), row by row, if the view can read them.
  virtual bool depth(int width, int height, std::vector<std::uint16_t>& out) = 0;

 protected:
  // Prints a refusal once for the link's life.
  void warn_once(const std::string& what) { warnings_.warn(what); }

 private:
  once_warnings warnings_;
};

// The configurations the GL driver draws through (TAILOR_CONFIG), first the default; and one
// by name, or an error naming the choices.
const std::vector<const link_configuration*>& gl_configurations();
const link_configuration& gl_configuration(const std::string& name);

// A board link for a configuration and a view by name ("csim", "cycle" or "rtl"); throws,
// naming the choices, for another name. With `overlap`, a C-sim that can draws on a thread of
// its own (the same bits either way).
std::unique_ptr<board_link> make_board_link(const std::string& configuration, const std::string& view, bool overlap = true);

// Each configuration's own (gl/gv_links.cpp, gl/ir_links.cpp).
const link_configuration& gv_link_configuration();
const link_configuration& gv32_link_configuration();
const link_configuration& ir_link_configuration();
std::unique_ptr<board_link> make_gv_link(const std::string& view, bool overlap);
std::unique_ptr<board_link> make_gv32_link(const std::string& view, bool overlap);
std::unique_ptr<board_link> make_ir_link(const std::string& view);

}  // namespace tailor::gl
