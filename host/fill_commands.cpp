// Command lists for the serial fill, from the C-sim's records and span databases.
#include "host/fill_commands.hpp"

#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "host/geometry.hpp"
#include "host/to_fixed.hpp"
#include "raster/serial_fill_unit.hpp"

namespace tailor::host {

namespace {
using C = raster::ir_config;
using V = hls::value_domain;
using layout = raster::serial_fill_layout<C>;

template <class T>
void put_packed(std::vector<std::uint16_t>& out, const T& value) {
  for (const auto w : raster::pack(value)) {
    out.push_back(static_cast<std::uint16_t>(w & 0xffff));
    out.push_back(static_cast<std::uint16_t>(w >> 16));
  }
}

// One band's list: its spans in line order, then the textures, then the records.
fill_batch make_batch(const raster::frame_job<C>& job, const raster::csim<C>& sim, int first, int last) {
  fill_batch b;
  b.first_line = first;
  b.last_line = last;
  std::map<std::uint64_t, std::uint64_t> renumbered;  // frame triangle id -> list id
  std::vector<std::uint64_t> order;
  std::vector<std::uint16_t> spans;
  for (int y = first; y <= last; ++y) {
    const auto& line = sim.line(y);
    for (int i = 0; i < line.count; ++i) {
      const auto& e = line.entry[static_cast<std::size_t>(i)];
      raster::serial_span<C, V> s;
      s.x0 = e.x0;
      s.x1 = e.x1;
      s.y = raster::line_y<C, V>(y);
      s.tri = e.tri;
      const auto id = e.tri.to_uint64();
      if (id != static_cast<std::uint64_t>(raster::background_id<C>)) {
        auto [it, added] = renumbered.try_emplace(id, order.size());
        if (added) order.push_back(id);
        s.tri = raster::triangle_id<C, V>(static_cast<long long>(it->second));
        if (static_cast<bool>(sim.records()[id].shading.textured)) b.textures = true;
      }
      put_packed(spans, s);
      ++b.spans;
    }
  }
  b.triangles = static_cast<int>(order.size());
  const int texture_at = layout::first_span + static_cast<int>(spans.size());  // even: 32-bit words
  const int texture_words = b.textures ? 2 * static_cast<int>(job.texture_words.size()) : 0;
  const int record_base = texture_at + texture_words;
  b.words.assign(layout::header_words, 0);
  b.words[0] = static_cast<std::uint16_t>(b.spans);
  b.words[1] = static_cast<std::uint16_t>(record_base);
  std::vector<std::uint16_t> constants;
  put_packed(constants, job.constants);
  std::copy(constants.begin(), constants.end(), b.words.begin() + 2);
  b.words.insert(b.words.end(), spans.begin(), spans.end());
  if (b.textures) {
    for (const auto w : job.texture_words) {
      b.words.push_back(static_cast<std::uint16_t>(w & 0xffff));
      b.words.push_back(static_cast<std::uint16_t>(w >> 16));
    }
  }
  for (const auto id : order) {
    const auto& r = sim.records()[id];
    for (const auto& plane : r.planes) put_packed(b.words, plane);
    auto x = r.shading;
    // The texture's words now start at word texture_at / 2 of the buffer, not at bank M0's base.
    x.tex_base = hls::wrap<hls::uint<20>>(hls::uint<21>(texture_at / 2) + r.shading.tex_base - hls::uint<20>(job.texture_base));
    put_packed(b.words, x);
  }
  return b;
}

std::size_t words_of(int spans, int triangles, bool textures, std::size_t texture_words) {
  return static_cast<std::size_t>(layout::header_words + layout::span_words * spans + layout::record_words * triangles) +
         (textures ? 2 * texture_words : 0);
}
}  // namespace

std::vector<fill_batch> fill_batches(const raster::frame_job<C>& job, const raster::csim<C>& sim, int capacity) {
  if (capacity > layout::memory_words) {
    throw std::invalid_argument(fmt::format("fill_batches: capacity {} words, the command buffer holds {}", capacity, layout::memory_words));
  }
  std::vector<fill_batch> batches;
  int first = 0;
  while (first < C::height) {
    // Grow the band a line at a time while its list fits.
    int last = first - 1;
    std::set<std::uint64_t> seen;  // the band's triangles
    int spans = 0;
    bool textures = false;
    for (int y = first; y < C::height; ++y) {
      const auto& line = sim.line(y);
      std::set<std::uint64_t> added;  // the line's triangles the band does not have yet
      bool line_textured = false;
      for (int i = 0; i < line.count; ++i) {
        const auto id = line.entry[static_cast<std::size_t>(i)].tri.to_uint64();
        if (id == static_cast<std::uint64_t>(raster::background_id<C>)) continue;
        if (!seen.contains(id)) added.insert(id);
        if (static_cast<bool>(sim.records()[id].shading.textured)) line_textured = true;
      }
      if (words_of(spans + line.count, static_cast<int>(seen.size() + added.size()), textures || line_textured,
                   job.texture_words.size()) > static_cast<std::size_t>(capacity)) {
        break;
      }
      seen.merge(added);
      spans += line.count;
      textures = textures || line_textured;
      last = y;
    }
    if (last < first) {
      throw std::runtime_error(fmt::format("fill_batches: line {} alone needs more than the command buffer's {} words", first, capacity));
    }
    batches.push_back(make_batch(job, sim, first, last));
    first = last + 1;
  }
  return batches;
}

std::vector<std::vector<std::uint16_t>> board_frame::lists() const {
  std::vector<std::vector<std::uint16_t>> out;
  for (const auto& b : batches) out.push_back(b.words);
  return out;
}

board_frame prepare_board_frame(const scene& s, int frame, int capacity) {
  quantise_stats q;
  const auto job = to_fixed(s, project_frame(s, frame), place_textures(s), q);
  raster::csim<C> sim;
  board_frame b;
  sim.render(job, b.pixels);
  b.batches = fill_batches(job, sim, capacity);
  return b;
}

}  // namespace tailor::host
