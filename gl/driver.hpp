// The GL driver, the host side of the paper's architecture: window triangles quantised into
// the configuration's formats and batched into triangle lists, textures placed through the
// texture cache, batches sent over the board link, the frame read back, and per-frame
// statistics written to the JSON file TAILOR_STATS names.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <map>
#include <string>
#include <vector>

#include "gl/board_link.hpp"
#include "gl/state.hpp"
#include "gl/texture_cache.hpp"
#include "host/gv_geometry.hpp"

namespace tailor::gl {

// The depth test a batch takes (the hardware's control registers).
struct depth_state {
  raster::depth_func func = raster::depth_func::less;
  bool write = true;
  bool operator==(const depth_state&) const = default;
};

struct frame_stats {
  long long frame = 0, batches = 0, triangles = 0, degenerate = 0, no_pixel = 0;
  long long over_limit = 0, untextured = 0;  // whole-frame links: triangles dropped, textures that did not fit
  long long command_bytes = 0, texture_bytes = 0;
  long long texture_hits = 0, texture_misses = 0, texture_evictions = 0;
  std::uint64_t cycles = 0;  // device cycles, summed over the frame's batches (0 in the C-sim)
  std::uint64_t fragments = 0, pixels_written = 0;
  std::uint64_t spans_dropped = 0;  // span buffer: a line's database full (the documented policy drops the span)
  std::string limiting_stage;  // fill or setup, where the view is timed
};

class driver {
 public:
  driver(std::unique_ptr<board_link> link, std::string stats_path);
  ~driver();

  std::string view() const { return link_->view(); }
  const link_configuration& configuration() const { return link_->configuration(); }
  // Starts a frame (colour, GL's clear colour in [0, 1]) or a new depth frame (depth).
  void clear(bool colour, const std::array<double, 3>& background, bool depth);
  // A window triangle (counter-clockwise on screen, y down) with its texture, if any.
  void draw(const host::window_triangle& t, const texture_object* texture, GLuint texture_name, const depth_state& depth);
  // A deleted texture: its words in the bank are free once the batch that uses it is sent.
  void forget_texture(GLuint name) {
    flush();
    cache_.forget(name);
  }
  // Ends the batch being built: its last part sent.
  void flush();
  // The frame as the board holds it (after a flush).
  frame_words frame();
  bool depth(int width, int height, std::vector<std::uint16_t>& out) {
    flush();
    account();
    return link_->depth(width, height, out);
  }
  const texture_cache_counts& texture_counts() const { return cache_.counts(); }
  const std::vector<frame_stats>& frames() const { return frames_; }

 private:
  // Sends the triangles the batch has gathered since its last part.
  void send_part();
  // The costs of the draws sent, once they are drawn, into the frame's statistics.
  void account();
  void write_stats() const;
  // The texture's place in the bank for the batch being built, uploaded on a miss; null
  // where a whole-frame link has no room left for it this frame.
  const texture_place* place_texture(const texture_object& texture, GLuint name);
  void warn_once(const std::string& what) { warnings_.warn(what); }

  std::unique_ptr<board_link> link_;
  const link_configuration& config_;
  std::size_t part_size_;  // the link's, asked once: a triangle's test, not a virtual call
  std::string stats_path_;
  texture_cache cache_;
  std::size_t batch_pending_ = 0;  // triangles added to the link, not yet sent
  std::size_t batch_sent_ = 0;     // triangles of the batch sent in parts
  std::map<texture_cache::key, texture_place> batch_textures_;  // the batch's textures and their places
  depth_state batch_depth_;
  std::vector<frame_stats> frames_{frame_stats{}};
  once_warnings warnings_;
};

}  // namespace tailor::gl
