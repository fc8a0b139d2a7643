// Running colour frames (a colour configuration: gv, gv32) on a view of colour_top against the board model:
// the host writes each frame's triangles to the command bank (and the textures once),
// starts the frame, waits for done and reads the colour bank back. One session keeps its
// device and board from frame to frame, as the hardware does (the depth buffer's frame
// tags, the texel cache), so a run of frames costs what it would on the board.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "raster/colour_csim.hpp"
#include "tb/bank_ports.hpp"
#include "tb/board.hpp"
#include "tb/raster_run.hpp"
#include "tb/view.hpp"

namespace tailor::tb {

// The triangle list's first word in each of its banks: past the depth buffer, the frame and
// the textures, on a 4K-word boundary.
template <class C>
std::uint32_t colour_command_base(const raster::colour_frame_job<C>& job);

struct colour_frame_result {
  std::vector<std::uint32_t> frame;             // the colour bank's words
  std::map<std::string, std::uint64_t> status;  // status_* outputs at done (without the prefix)
  std::uint64_t cycles = 0;                     // device cycles from start to done
  bool finished = false;
  long long command_words = 0;
};

template <class C>
class colour_session_for {
 public:
  colour_session_for(view& device, const port_names& ports, int reset_cycles);

  // Renders one frame, or one batch of a frame (job.keep_colour, keep_depth); the textures are
  // written before the first and whenever they change, and the texel cache cleared then.
  colour_frame_result render(const raster::colour_frame_job<C>& job, std::uint64_t max_cycles = 4'000'000);
  const board& the_board() const { return board_; }

  // The host's part of a frame: the triangle list striped over its banks (raster::triangle_layout;
  // returns the words written), and the control registers (control_* inputs by name).
  static long long write_commands(board& b, const raster::colour_frame_job<C>& job);
  static std::map<std::string, hls::u128> control_of(const raster::colour_frame_job<C>& job);

 private:
  std::size_t input(const std::string& n) const;
  std::size_t output(const std::string& n) const;
  bool cycle(bool reset, bool start, bool may_finish, const std::map<std::string, hls::u128>& control);

  view& device_;
  port_names ports_;
  int reset_cycles_;
  bool reset_done_ = false;
  board board_;
  std::vector<std::uint32_t> textures_;
  std::map<std::string, std::size_t> in_, out_;
  std::unique_ptr<bank_ports> banks_;
  std::size_t done_ = 0, start_ = 0;
};

// The configurations' sessions (tb/colour_run.cpp instantiates these).
using colour_session = colour_session_for<raster::gv_config>;
using colour_session_gv32 = colour_session_for<raster::gv32_config>;

}  // namespace tailor::tb
