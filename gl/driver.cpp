// The GL driver's batching, texture placement and statistics.
#include "gl/driver.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace tailor::gl {

namespace {

std::uint64_t at(const std::map<std::string, std::uint64_t>& m, const std::string& k) {
  const auto it = m.find(k);
  return it == m.end() ? 0 : it->second;
}

}  // namespace

driver::driver(std::unique_ptr<board_link> link, std::string stats_path)
    : link_(std::move(link)),
      config_(link_->configuration()),
      part_size_(link_->part_size()),
      stats_path_(std::move(stats_path)),
      cache_(config_.texture_region_words) {}

driver::~driver() {
  try {
    flush();
    account();
    write_stats();
  } catch (const std::exception& e) {
    std::cerr << "tailor gl: " << e.what() << "\n";
  }
}

void driver::clear(bool colour, const std::array<double, 3>& background, bool depth) {
  if (config_.whole_frame && !colour) {
    // A span buffer has no depth buffer to clear: each frame's list is resolved whole.
    warn_once(std::string("glClear of the depth buffer alone: the ") + config_.name +
              " configuration's span buffer resolves a frame's triangles together; not applied");
    return;
  }
  flush();
  if (colour) account();
  if (colour && config_.whole_frame) batch_textures_.clear();
  if (colour && (frames_.back().batches > 0 || frames_.back().frame > 0 || frames_.size() > 1)) {
    frame_stats next;
    next.frame = frames_.back().frame + 1;
    frames_.push_back(next);
  }
  link_->clear(colour, background, depth);
}

const texture_place* driver::place_texture(const texture_object& texture, GLuint name) {
  const texture_cache::key k{name, texture.generation};
  // One lookup a texture a batch: the batch's triangles share its place.
  if (const auto known = batch_textures_.find(k); known != batch_textures_.end()) return &known->second;
  auto& f = frames_.back();
  if (texture.width > config_.max_texture_side || texture.height > config_.max_texture_side) {
    warn_once(std::string("a texture of ") + std::to_string(texture.width) + "x" + std::to_string(texture.height) + ": the " +
              config_.name + " configuration samples at most " + std::to_string(config_.max_texture_side) +
              " texels a side; drawn untextured");
    ++f.untextured;
    return nullptr;
  }
  const auto words = link_->texture_words(texture.width, texture.height);
  auto in_use = [&](const texture_cache::key& u) { return batch_textures_.count(u) != 0; };
  auto p = cache_.place(k, words, in_use);
  if (!p && !config_.whole_frame) {
    flush();
    p = cache_.place(k, words, in_use);
  }
  if (!p) {
    // A whole-frame link draws the frame's list at once: its textures must all be in the bank.
    warn_once(std::string("the textures of one frame exceed the ") + config_.name +
              " configuration's texture region; the triangles of those that do not fit are drawn untextured");
    ++f.untextured;
    return nullptr;
  }
  if (p->uploaded) {
    f.texture_bytes += 4LL * link_->write_texture(p->base, texture.rgba.data(), texture.width, texture.height);
    ++f.texture_misses;
  } else {
    ++f.texture_hits;
  }
  return &batch_textures_.emplace(k, texture_place{p->base, texture.width, texture.height}).first->second;
}

void driver::draw(const host::window_triangle& t, const texture_object* texture, GLuint texture_name, const depth_state& depth) {
  if (config_.whole_frame) {
    const bool nearest_wins = depth.func == raster::depth_func::less || depth.func == raster::depth_func::lequal;
    if (!nearest_wins || !depth.write) {
      warn_once(std::string("a depth test other than GL_LESS or GL_LEQUAL with writes on: the ") + config_.name +
                " configuration's span buffer draws the nearest surface of every pixel");
    }
  } else {
    const std::size_t open = batch_sent_ + batch_pending_;
    if (open > 0 && (depth != batch_depth_ || open >= config_.batch_limit)) flush();
    batch_depth_ = depth;
  }
  const texture_place* place = texture != nullptr ? place_texture(*texture, texture_name) : nullptr;
  quantise_counts q;
  if (link_->add(t, place, q)) ++batch_pending_;
  auto& f = frames_.back();
  f.degenerate += q.degenerate;
  f.no_pixel += q.no_pixel;
  if (q.over_limit > 0) {
    f.over_limit += q.over_limit;
    warn_once(std::string("more than ") + std::to_string(config_.batch_limit) + " triangles in one frame: the " + config_.name +
              " configuration's triangle ids hold no more; the rest are not drawn (counted in TAILOR_STATS)");
  }
  if (part_size_ > 0 && batch_pending_ >= part_size_) send_part();
}

void driver::send_part() {
  if (batch_pending_ == 0) return;
  frames_.back().command_bytes += 4LL * static_cast<long long>(batch_pending_) * config_.triangle_words;
  batch_sent_ += batch_pending_;
  batch_pending_ = 0;
  link_->draw(batch_depth_.func, batch_depth_.write);
}

void driver::flush() {
  send_part();
  if (batch_sent_ == 0) return;
  auto& f = frames_.back();
  f.triangles += static_cast<long long>(batch_sent_);
  ++f.batches;
  f.texture_evictions = cache_.counts().evictions;
  batch_sent_ = 0;
  // A whole-frame link keeps the frame's textures in place until the next frame.
  if (!config_.whole_frame) batch_textures_.clear();
}

void driver::account() {
  const auto r = link_->drawn();
  auto& f = frames_.back();
  f.cycles += r.cycles;
  f.fragments += at(r.status, "fragments") + at(r.status, "pixels_fragments");
  f.pixels_written += at(r.status, "pixels_written");
  f.spans_dropped += at(r.status, "spans_dropped");
  if (!r.limiting_stage.empty()) f.limiting_stage = r.limiting_stage;
}

frame_words driver::frame() {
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
                      {"over_limit", f.over_limit},
                      {"untextured", f.untextured},
                      {"spans_dropped", f.spans_dropped},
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
  nlohmann::json j{{"configuration", config_.name},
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
