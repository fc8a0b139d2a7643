// A testbench model of a DVI sink: watches de, the syncs and the 12-bit colour each pixel
// clock, measures the timing (clocks a line, lines a frame, active pixels) and captures
// whole frames from the first active line after a vertical sync.
#pragma once

#include <cstdint>
#include <vector>

namespace tailor::tb {

struct captured_frame {
  int width = 0, height = 0;
  std::vector<std::uint16_t> rgb;  // (r << 8) | (g << 4) | b, row-major
  std::vector<int> line_lengths;   // active pixels of each line
};

class video_sink {
 public:
  video_sink(int width, int height) : width_(width), height_(height) {}

  void step(bool de, bool hsync_n, bool vsync_n, int r, int g, int b) {
    ++clock_;
    if (!hsync_n && last_hsync_n_) {
      if (last_hsync_fall_ >= 0) clocks_per_line = clock_ - last_hsync_fall_;
      last_hsync_fall_ = clock_;
      ++lines_since_vsync_;
    }
    if (!vsync_n && last_vsync_n_) {
      if (seen_vsync_) lines_per_frame = lines_since_vsync_;
      seen_vsync_ = true;
      lines_since_vsync_ = 0;
      capturing_ = true;
      current_ = {width_, height_, {}, {}};
      line_length_ = 0;
    }
    if (capturing_) {
      if (de) {
        current_.rgb.push_back(static_cast<std::uint16_t>((r << 8) | (g << 4) | b));
        ++line_length_;
      } else if (last_de_) {
        current_.line_lengths.push_back(line_length_);
        line_length_ = 0;
        if (static_cast<int>(current_.line_lengths.size()) == height_) {
          frames.push_back(current_);
          capturing_ = false;
        }
      }
    }
    last_de_ = de;
    last_hsync_n_ = hsync_n;
    last_vsync_n_ = vsync_n;
  }

  std::vector<captured_frame> frames;
  long long clocks_per_line = 0, lines_per_frame = 0;

 private:
  int width_, height_;
  long long clock_ = 0, last_hsync_fall_ = -1, lines_since_vsync_ = 0;
  bool last_de_ = false, last_hsync_n_ = true, last_vsync_n_ = true, seen_vsync_ = false, capturing_ = false;
  captured_frame current_;
  int line_length_ = 0;
};

}  // namespace tailor::tb
