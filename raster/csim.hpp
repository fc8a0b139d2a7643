// The untimed C-sim: every stage's datapath functions called from plain loops, in the order
// the hardware runs them, so its frames are the hardware's frames bit for bit.
#pragma once

#include <vector>

#include "raster/frame.hpp"
#include "raster/sensor.hpp"
#include "raster/setup.hpp"

namespace tailor::raster {

template <class C>
class csim {
 public:
  using V = hls::value_domain;

  // The frame's pixels, as the bits of their slot in a bank word, fit 16 bits (the infrared
  // fill writes two a word).
  static_assert(C::pixel_format::slot_bits <= 16, "csim: a frame pixel of more than 16 bits");

  // Renders a frame into `pixels` (row-major, C::width x C::height): each pixel's counts
  // through the configuration's shading unit (for the built-in one, the counts themselves).
  raster_counts render(const frame_job<C>& job, std::vector<std::uint16_t>& pixels) {
    begin();
    for (const auto& t : job.triangles) add(t);
    return fill(job, pixels);
  }

  // The same frame in parts, for a host that sends its triangles as they come (the GL
  // driver): begin(), add() for each triangle in order (setup and span insertion; its id is
  // its place in that order), then fill() with the frame's textures and constants.
  void begin() {
    n_ = {};
    records_.clear();
    for (auto& line : lines_) line.clear();
  }
  void add(const input_triangle<C, V>& t) {
    auto natural = [](const auto& a, const auto& b) { return a * b; };
    ++n_.triangles;
    const triangle_id<C, V> id(static_cast<long long>(records_.size()));
    const auto& rec = records_.emplace_back(setup_in_order<C>(t));
    if (!static_cast<bool>(rec.valid)) return;
    ++n_.valid_triangles;
    for (auto w = walk_start<C>(rec, natural); !static_cast<bool>(walk_done<C>(rec, w)); w = walk_next<C>(rec, w)) {
      hls::uint<1> nonempty;
      const auto s = walk_span<C>(rec, w, id, nonempty);
      if (!static_cast<bool>(nonempty)) continue;
      ++n_.spans;
      if (!lines_[s.y.to_uint64()].insert(entry_of<C>(s))) ++n_.spans_dropped;
    }
  }
  // Fill: every line's visible spans, left to right.
  raster_counts fill(const frame_job<C>& job, std::vector<std::uint16_t>& pixels) {
    raster_counts n = n_;
    pixels.assign(static_cast<std::size_t>(C::width) * C::height, 0);
    for (int y = 0; y < C::height; ++y) {
      const auto& line = lines_[static_cast<std::size_t>(y)];
      n.db_peak = std::max<long long>(n.db_peak, line.peak);
      for (int i = 0; i < line.count; ++i) {
        const auto& e = line.entry[static_cast<std::size_t>(i)];
        ++n.visible_spans;
        fill_span(job, e, static_cast<int>(y), pixels, n);
      }
    }
    return n;
  }

  // What the last render computed on the way: setup records and each line's span database
  // (the host side of the partition where setup and insertion run in software).
  const std::vector<triangle_record<C, V>>& records() const { return records_; }
  const line_db<C>& line(int y) const { return lines_[static_cast<std::size_t>(y)]; }

  // The sensor stage over a rendered frame (edges repeat the border pixels).
  static std::vector<std::uint16_t> sensor(const std::vector<std::uint16_t>& frame, std::uint32_t seed, int frame_index) {
    std::vector<std::uint16_t> out(frame.size());
    for (int y = 0; y < C::height; ++y) {
      const auto ys = neighbours<C::height>(y);
      for (int x = 0; x < C::width; ++x) {
        const auto xs = neighbours<C::width>(x);
        std::array<hls::uint<C::pixel_bits>, 9> w;
        for (std::size_t j = 0; j < 3; ++j)
          for (std::size_t i = 0; i < 3; ++i) w[3 * j + i] = hls::uint<C::pixel_bits>(frame[ys[j] * C::width + xs[i]]);
        const auto h = sensor_hash<V>(hls::uint<32>(seed), hls::uint<16>(frame_index & 0xffff), hls::uint<10>(x), hls::uint<10>(y));
        out[static_cast<std::size_t>(y) * C::width + x] = static_cast<std::uint16_t>(sensor_pixel<C>(w, h).to_uint64());
      }
    }
    return out;
  }

 private:
  // The coordinates of p's neighbours along an axis of `Side` pixels, by the sensor stage's
  // edge rule.
  template <int Side>
  static std::array<std::size_t, 3> neighbours(int p) {
    const auto around = sensor_neighbours<Side>(hls::uint<hls::clog2(Side)>(p));
    return {around[0].to_uint64(), around[1].to_uint64(), around[2].to_uint64()};
  }

  void fill_span(const frame_job<C>& job, const db_entry<C, V>& e, int y, std::vector<std::uint16_t>& pixels,
                 raster_counts& n) {
    const int x0 = static_cast<int>(e.x0.to_uint64()), x1 = static_cast<int>(e.x1.to_uint64());
    n.pixels += x1 - x0 + 1;
    if (e.tri.to_uint64() == static_cast<std::uint64_t>(background_id<C>)) {
      n.background_pixels += x1 - x0 + 1;
      const auto sky = static_cast<std::uint16_t>(shaded_slot<typename C::shader>(job.constants.sky));
      for (int x = x0; x <= x1; ++x) pixels[static_cast<std::size_t>(y) * C::width + x] = sky;
      return;
    }
    const auto& rec = records_[e.tri.to_uint64()];
    const auto& look = rec.shading;
    const bool textured = static_cast<bool>(look.textured);
    // Lane 0 of the group holding x0, as the fill unit evaluates it; lanes step a group at a time.
    const int first_group = x0 / C::lanes, last_group = x1 / C::lanes;
    auto lane0 = values_at_group<C>(rec.planes, hls::uint<C::x_bits>(first_group * C::lanes), line_y<C, V>(y), natural_product{});
    // Within a group, each pixel is the previous one plus dx: the same integers as the
    // fill unit's lane offsets (exact arithmetic), at one add per attribute.
    // Only the attributes this triangle uses are stepped, and a part of the model whose
    // result is known is skipped: without a heat source the heat term is 0.
    const bool heated = look.heat.to_uint64() != 0;
    const auto heat_known = heated ? heat_term_is::computed : heat_term_is::zero;
    auto step = [&](attribute_values<C, V>& v, int pixels) {
      for (int a = 0; a < attribute_count; ++a) {
        const bool used = a == attr_q || a == attr_intensity || ((a == attr_u || a == attr_v) && textured) ||
                          (a >= attr_rx && heated);
        if (used) v[a] = value_step<C>(v[a], rec.planes[a].dx, pixels);
      }
    };
    for (int g = first_group; g <= last_group; ++g) {
      auto v = lane0;
      for (int lane = 0; lane < C::lanes; ++lane) {
        const int x = g * C::lanes + lane;
        if (lane > 0) step(v, 1);
        if (x < x0 || x > x1) continue;
        hls::uint<8> texel;
        if (textured) {
          ++n.textured_pixels;
          const auto a = texel_of<C>(v, look.tex_log2_width, look.tex_log2_height, look.tex_base);
          const auto index = static_cast<std::size_t>(a.word.to_uint64()) - job.texture_base;
          const std::uint32_t word = index < job.texture_words.size() ? job.texture_words[index] : 0;
          texel = texel_from_word<C>(hls::uint<32>(word), a.byte);
        }
        const auto p = shade<C>(v, texel, look.textured, look.heat, job.constants, [] {}, natural_product{}, heat_known);
        pixels[static_cast<std::size_t>(y) * C::width + x] = static_cast<std::uint16_t>(shaded_slot<typename C::shader>(p));
      }
      step(lane0, C::lanes);
    }
  }

  raster_counts n_;  // setup's and insertion's counts since begin()
  std::vector<triangle_record<C, V>> records_;
  std::array<line_db<C>, C::height> lines_;
};

}  // namespace tailor::raster
