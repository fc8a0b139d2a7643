// The GL driver's batching, texture placement and statistics.
#include "gl/driver.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

#include "gl/frame_colour.hpp"
#include "raster/triangle_fetch.hpp"

namespace tailor::gl {

namespace {

// A batch's triangle list must fit in the banks past the texture region (docs/banks.md,
// docs/gl.md): 5 words of each bank a triangle.
constexpr std::size_t batch_limit = std::min<std::size_t>(
    gv::max_triangles, (static_cast<std::size_t>(raster::bank_words) - texture_region_words) / raster::triangle_layout<gv>::groups);

std::uint64_t at(const std::map<std::string, std::uint64_t>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? 0 : it->second;
}

}  // namespace

driver::driver(std::unique_ptr<board_link> link, std::string stats_path)
    : link_(std::move(link)), part_size_(link_->part_size()), stats_path_(std::move(stats_path)), cache_(texture_region_words) {}

driver::~driver() {
  try {
    flush();
    account();
    write_stats();
  } catch (const std::exception& e) {
    std::cerr << "tailor gl: " << e.what() << "\n";
  }
}

void driver::clear(bool colour, const std::array<int, 3>& background, bool depth) {
  flush();
  if (colour) account();
  if (colour && (frames_.back().batches > 0 || frames_.back().frame > 0 || frames_.size() > 1)) {
    frame_stats next;
    next.frame = frames_.back().frame + 1;
    frames_.push_back(next);
  }
  link_->clear(colour, background, depth);
}

void driver::draw(const host::window_triangle& t, const texture_object* texture, GLuint texture_name, const depth_state& depth) {
  const std::size_t open = batch_sent_ + batch_.size();
  if (open > 0 && (depth != batch_depth_ || open >= batch_limit)) flush();
  batch_depth_ = depth;
  host::gv_texture_ref ref;
  if (texture != nullptr) {
    const texture_cache::key k{texture_name, texture->generation};
    // One lookup a texture a batch: the batch's triangles share its place.
    auto known = batch_textures_.find(k);
    if (known == batch_textures_.end()) {
      const auto words = static_cast<std::uint32_t>((static_cast<std::size_t>(texture->width) * texture->height + 1) / 2);
      auto in_use = [&](const texture_cache::key& u) { return batch_textures_.count(u) != 0; };
      auto p = cache_.place(k, words, in_use);
      if (!p) {
        flush();
        p = cache_.place(k, words, in_use);
      }
      auto& f = frames_.back();
      if (p->uploaded) {
        upload_.clear();
        // Texels scaled as vertex colours are: rounded to 5 bits as GL rounds.
        scaled_.resize(texture->rgba.size());
        for (std::size_t i = 0; i < scaled_.size(); ++i) scaled_[i] = frame_channel(texture->rgba[i]);
        host::append_gv_texture_words(scaled_.data(), texture->width, texture->height, upload_);
        link_->write_texture_words(p->base, upload_);
        f.texture_bytes += 4LL * static_cast<long long>(upload_.size());
        ++f.texture_misses;
      } else {
        ++f.texture_hits;
      }
      known = batch_textures_.emplace(k, p->base).first;
    }
    ref = {known->second, texture->width, texture->height};
  }
  host::gv_quantise_stats q;
  raster::input_triangle<gv, hls::value_domain> fixed;
  if (host::quantise_gv_triangle(t, texture != nullptr ? &ref : nullptr, fixed, q)) batch_.push_back(fixed);
  frames_.back().degenerate += q.degenerate;
  frames_.back().no_pixel += q.no_pixel;
  if (part_size_ > 0 && batch_.size() >= part_size_) send_part();
}

void driver::send_part() {
  if (batch_.empty()) return;
  frames_.back().command_bytes += 4LL * static_cast<long long>(batch_.size()) * raster::triangle_layout<gv>::words;
  batch_sent_ += batch_.size();
  link_->draw(batch_, batch_depth_.func, batch_depth_.write);
  batch_.clear();
}

void driver::flush() {
  send_part();
  if (batch_sent_ == 0) return;
  auto& f = frames_.back();
  f.triangles += static_cast<long long>(batch_sent_);
  ++f.batches;
  f.texture_evictions = cache_.counts().evictions;
  batch_sent_ = 0;
  batch_textures_.clear();
}

void driver::account() {
  const auto r = link_->drawn();
  auto& f = frames_.back();
  f.cycles += r.cycles;
  f.fragments += at(r.status, "fragments") + at(r.status, "pixels_fragments");
  f.pixels_written += at(r.status, "pixels_written");
  if (r.cycles > 0) {
    const auto busy = at(r.status, "pixels_emit_busy") + at(r.status, "pixels_resolve_cycles") + at(r.status, "pixels_clear_cycles");
    const auto starved = r.cycles > busy ? r.cycles - busy : 0;
    f.limiting_stage = at(r.status, "walk_stalled") >= starved ? "fill" : "setup";
  }
}

const std::vector<std::uint32_t>& driver::frame() {
  flush();
  account();
  write_stats();
  return link_->frame();
}

void driver::write_stats() const {
  if (stats_path_.empty()) return;
  nlohmann::json frames = nlohmann::json::array();
  for (const auto& f : frames_) {
    frames.push_back({{"frame", f.frame},
                      {"batches", f.batches},
                      {"triangles", f.triangles},
                      {"degenerate", f.degenerate},
                      {"no_pixel_centre", f.no_pixel},
                      {"dma_bytes", f.command_bytes + f.texture_bytes},
                      {"command_bytes", f.command_bytes},
                      {"texture_bytes", f.texture_bytes},
                      {"texture_hits", f.texture_hits},
                      {"texture_misses", f.texture_misses},
                      {"cycles", f.cycles},
                      {"fragments", f.fragments},
                      {"pixels_written", f.pixels_written},
                      {"limiting_stage", f.limiting_stage.empty() ? nlohmann::json(nullptr) : nlohmann::json(f.limiting_stage)}});
  }
  const auto& c = cache_.counts();
  const long long lookups = c.hits + c.misses;
  nlohmann::json j{{"configuration", gv::name},
                   {"view", link_->view()},
                   {"frames", frames},
                   {"texture_cache",
                    {{"capacity_bytes", 4LL * cache_.capacity()},
                     {"hits", c.hits},
                     {"misses", c.misses},
                     {"evictions", c.evictions},
                     {"bytes_uploaded", c.bytes_uploaded},
                     {"hit_rate", lookups > 0 ? static_cast<double>(c.hits) / static_cast<double>(lookups) : 0.0}}}};
  std::ofstream out(stats_path_);
  if (!out) {
    std::cerr << "tailor gl: cannot write TAILOR_STATS file " << stats_path_ << "\n";
    return;
  }
  out << j.dump(2) << "\n";
}

}  // namespace tailor::gl
