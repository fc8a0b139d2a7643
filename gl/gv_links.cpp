// The views of the gv configuration behind the driver's board interface: the untimed C-sim,
// and the cycle model and Verilated RTL on the board model (tb::colour_session).
#include <optional>
#include <stdexcept>
#include <utility>

#include "Vcolour_raster_gv_adapter.hpp"
#include "gl/board_link.hpp"
#include "gl/frame_colour.hpp"
#include "gl/ordered_worker.hpp"
#include "raster/colour_top.hpp"
#include "raster/triangle_fetch.hpp"
#include "tb/colour_run.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::gl {

namespace {

using gv = raster::gv_config;
using V = hls::value_domain;
using P = gv::pixel_format;
using triangles = std::vector<raster::input_triangle<gv, V>>;

// The texture bank's words that the driver's texture cache may use; the rest of the bank
// holds the triangle list (docs/gl.md, "The board").
constexpr std::uint32_t texture_region_words = 1u << 18;

void check_region(std::uint32_t first, std::size_t words) {
  if (first + words > texture_region_words) {
    throw std::out_of_range("board link: texture words " + std::to_string(first) + " .. " + std::to_string(first + words) +
                            " are past the texture region's " + std::to_string(texture_region_words));
  }
}

// A bank-word slot's bits to the 8-bit channels GL reads (bit replication), for every value a
// slot can hold: built once from unpack_word, so the layout has one source.
const std::vector<std::array<std::uint8_t, 3>>& widened_slots() {
  static_assert(P::slot_bits <= 16, "widened_slots: a table of every slot value");
  static const auto table = [] {
    std::vector<std::array<std::uint8_t, 3>> t(std::size_t{1} << P::slot_bits);
    auto widen = [](std::uint64_t v) { return static_cast<std::uint8_t>((v << 3) | (v >> 2)); };
    for (std::uint32_t v = 0; v < t.size(); ++v) {
      const auto px = raster::unpack_word<P>(v)[0];
      t[v] = {widen(px.r.to_uint64()), widen(px.g.to_uint64()), widen(px.b.to_uint64())};
    }
    return t;
  }();
  return table;
}

frame_words words_of(const std::vector<std::uint32_t>& frame) {
  return {&frame, gv::width / P::pixels_per_word, P::pixels_per_word, P::slot_bits, &widened_slots()};
}

std::array<int, 3> channels_of(const std::array<double, 3>& colour) {
  return {frame_channel(colour[0]), frame_channel(colour[1]), frame_channel(colour[2])};
}

// What the gv links share: the configuration, the texel format, and the quantisation into the
// list of the next draw (on the host's thread).
class gv_link : public board_link {
 public:
  const link_configuration& configuration() const override { return gv_link_configuration(); }
  std::uint32_t texture_words(int width, int height) const override {
    return static_cast<std::uint32_t>((static_cast<std::size_t>(width) * static_cast<std::size_t>(height) + 1) / 2);
  }
  std::uint32_t write_texture(std::uint32_t first, const std::uint8_t* rgba, int width, int height) override {
    // Texels scaled as vertex colours are: rounded to 5 bits as GL rounds.
    scaled_.resize(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t i = 0; i < scaled_.size(); ++i) scaled_[i] = frame_channel(rgba[i]);
    upload_.clear();
    host::append_gv_texture_words(scaled_.data(), width, height, upload_);
    write_texture_words(first, upload_);
    return static_cast<std::uint32_t>(upload_.size());
  }
  bool add(const host::window_triangle& t, const texture_place* texture, quantise_counts& counts) override {
    host::gv_quantise_stats q;
    const bool sent = host::quantise_gv_triangle(t, texture, fixed_, q);
    if (sent) pending_.push_back(fixed_);
    counts.degenerate += q.degenerate;
    counts.no_pixel += q.no_pixel;
    return sent;
  }

 protected:
  virtual void write_texture_words(std::uint32_t first, const std::vector<std::uint32_t>& words) = 0;
  triangles pending_;  // added since the last draw

 private:
  raster::input_triangle<gv, V> fixed_;
  std::vector<std::uint8_t> scaled_;
  std::vector<std::uint32_t> upload_;
};

// The C-sim keeps the frame and the depth buffer between batches, as the board's banks do.
// With overlap, a thread of its own carries out the commands in order while the host goes on
// with its geometry; the host waits for it where it reads the board.
class csim_link final : public gv_link {
 public:
  explicit csim_link(bool overlap) {
    job_.texture_words.assign(texture_region_words, 0);
    raster::colour_csim<gv>::clear_colour({0, 0, 0}, frame_);
    if (overlap) {
      worker_.emplace([this](command& c) { drawn_ += carry_out(c); }, [this](command& c) { recycle(c); }, queue_limit);
    }
  }
  std::string view() const override { return "csim"; }
  void clear(bool colour, const std::array<double, 3>& background, bool depth) override {
    submit(command{.kind = command::clear, .colour = colour, .depth = depth, .background = channels_of(background)});
  }
  void draw(raster::depth_func depth, bool depth_write) override {
    if (pending_.empty()) return;
    command c{.kind = command::draw, .func = depth, .depth_write = depth_write};
    c.list.swap(pending_);
    auto take_spare = [&] {
      if (spare_.empty()) return;
      pending_.swap(spare_.back());
      spare_.pop_back();
    };
    if (worker_) {
      worker_->locked(take_spare);
    } else {
      take_spare();
    }
    submit(std::move(c));
  }
  // Parts small enough that the thread starts drawing soon after the host starts a batch.
  std::size_t part_size() const override { return worker_ ? 256 : 0; }
  batch_result drawn() override {
    if (worker_) worker_->wait();
    return std::exchange(drawn_, {});
  }
  frame_words frame() override {
    if (worker_) worker_->wait();
    return words_of(frame_);
  }
  bool depth(int width, int height, std::vector<std::uint16_t>& out) override {
    if (worker_) worker_->wait();
    out.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) out[static_cast<std::size_t>(y * width + x)] = sim_.depth_at(x, y);
    }
    return true;
  }

 private:
  void write_texture_words(std::uint32_t first, const std::vector<std::uint32_t>& words) override {
    check_region(first, words.size());
    command c{.kind = command::texture, .first = first};
    c.words.assign(words.begin(), words.end());
    submit(std::move(c));
  }

  struct command {
    enum { texture, clear, draw } kind;
    std::uint32_t first = 0;  // texture
    std::vector<std::uint32_t> words;
    bool colour = false, depth = false;  // clear
    std::array<int, 3> background{};
    triangles list;  // draw
    raster::depth_func func = raster::depth_func::less;
    bool depth_write = true;
  };

  // Commands queued ahead of the thread, at most: the host runs at most this far ahead.
  static constexpr std::size_t queue_limit = 4;

  void submit(command c) {
    if (worker_) return worker_->submit(std::move(c));
    drawn_ += carry_out(c);
    recycle(c);
  }

  batch_result carry_out(command& c) {
    switch (c.kind) {
      case command::texture: std::copy(c.words.begin(), c.words.end(), job_.texture_words.begin() + c.first); break;
      case command::clear:
        if (c.colour) raster::colour_csim<gv>::clear_colour(c.background, frame_);
        if (c.depth) sim_.clear_depth();
        break;
      case command::draw: {
        job_.triangles.swap(c.list);
        job_.depth_function = c.func;
        job_.depth_write = c.depth_write;
        const auto n = sim_.draw(job_, frame_);
        job_.triangles.swap(c.list);
        batch_result r;
        r.status = {{"fragments", static_cast<std::uint64_t>(n.fragments)},
                    {"pixels_written", static_cast<std::uint64_t>(n.passed)},
                    {"texels", static_cast<std::uint64_t>(n.textured)}};
        return r;
      }
    }
    return {};
  }

  // A drawn list's storage, for the host's next (under the worker's lock, or with no thread).
  void recycle(command& c) {
    if (c.kind != command::draw) return;
    c.list.clear();
    spare_.push_back(std::move(c.list));
  }

  // The thread's alone while it runs (the host reads them after worker_->wait()): the C-sim,
  // its job, the frame and the costs drawn.
  raster::colour_csim<gv> sim_;
  raster::colour_frame_job<gv> job_;
  std::vector<std::uint32_t> frame_;
  batch_result drawn_;
  std::vector<triangles> spare_;  // drawn triangle lists, their storage for the host's next
  std::optional<ordered_worker<command>> worker_;  // last: its thread starts once the rest is built
};

// Named apart from ir_links.cpp's ir_top (see there).
template <class D>
using gv_top = raster::colour_top<gv, D>;

// The hardware draws each batch as a list of triangles with one depth test (control
// registers); a batch clears the colour (a new frame) and/or takes a new depth frame where
// the driver cleared them since the batch before, and keeps them otherwise (keep_colour,
// keep_depth), so a frame of several batches is drawn as the C-sim draws it.
class hardware_link final : public gv_link {
 public:
  explicit hardware_link(bool rtl) : rtl_(rtl), design_(hls::trace<gv_top>()), ports_(tb::port_names::of(design_)) {
    const int reset = tb::reset_to_fill_pipelines(design_);
    if (rtl_) {
      rtl_view_.emplace();
      session_.emplace(*rtl_view_, ports_, reset);
    } else {
      model_view_.emplace(std::make_unique<gv_top<V>>());
      session_.emplace(*model_view_, ports_, reset);
    }
    job_.texture_words.assign(texture_region_words, 0);
  }
  std::string view() const override { return rtl_ ? "rtl" : "cycle"; }
  void clear(bool colour, const std::array<double, 3>& background, bool depth) override {
    if (colour) {
      job_.background = channels_of(background);
      clear_colour_ = true;
    }
    clear_depth_ = clear_depth_ || depth;
  }
  void draw(raster::depth_func depth, bool depth_write) override {
    job_.triangles.swap(pending_);
    job_.depth_function = depth;
    job_.depth_write = depth_write;
    // The device's first batch starts a frame (black, as the C-sim's first), whatever was cleared.
    job_.keep_colour = started_ && !clear_colour_;
    job_.keep_depth = started_ && !clear_depth_;
    const auto r = session_->render(job_);
    job_.triangles.swap(pending_);
    pending_.clear();
    started_ = true;
    clear_colour_ = clear_depth_ = false;
    if (!r.finished) throw std::runtime_error("the " + view() + " view did not finish the frame");
    frame_ = r.frame;
    batch_result b{r.cycles, r.status, r.command_words};
    b.limiting_stage = limiting_stage(r.cycles, r.status);
    drawn_ += b;
  }
  batch_result drawn() override { return std::exchange(drawn_, {}); }
  frame_words frame() override {
    if (clear_colour_ || clear_depth_) draw(raster::depth_func::less, true);
    if (frame_.empty()) raster::colour_csim<gv>::clear_colour({0, 0, 0}, frame_);
    return words_of(frame_);
  }
  bool depth(int, int, std::vector<std::uint16_t>&) override { return false; }

 private:
  void write_texture_words(std::uint32_t first, const std::vector<std::uint32_t>& words) override {
    check_region(first, words.size());
    std::copy(words.begin(), words.end(), job_.texture_words.begin() + first);
  }
  // Fill-limited where the walker waited on the fill for longer than the fill waited for work.
  static std::string limiting_stage(std::uint64_t cycles, const std::map<std::string, std::uint64_t>& status) {
    auto at = [&](const std::string& k) {
      const auto it = status.find(k);
      return it == status.end() ? std::uint64_t{0} : it->second;
    };
    const auto busy = at("pixels_emit_busy") + at("pixels_resolve_cycles") + at("pixels_clear_cycles");
    const auto starved = cycles > busy ? cycles - busy : 0;
    return at("walk_stalled") >= starved ? "fill" : "setup";
  }

  bool rtl_;
  hls::net::design design_;
  tb::port_names ports_;
  std::optional<tb::value_view> model_view_;
  std::optional<tb::rtl_view<Vcolour_raster_gv_adapter>> rtl_view_;
  std::optional<tb::colour_session> session_;
  raster::colour_frame_job<gv> job_;
  std::vector<std::uint32_t> frame_;
  batch_result drawn_;
  bool started_ = false;                            // a batch has run since reset
  bool clear_colour_ = false, clear_depth_ = false;  // cleared since the last batch
};

}  // namespace

const link_configuration& gv_link_configuration() {
  static const link_configuration k = [] {
    link_configuration c;
    c.name = gv::name;
    c.purpose = "colour: 512x384 RGB555, 16-bit depth buffer, Gouraud, perspective-correct bilinear texture";
    c.width = gv::width;
    c.height = gv::height;
    c.subpixel_bits = gv::subpixel_bits;
    c.channel_bits = P::channel_bits[0];
    c.depth_buffer = true;
    c.perspective_texture = c.bilinear = c.clamp = true;
    c.max_texture_side = 1024;
    // A batch's triangle list must fit in the banks past the texture region (docs/banks.md,
    // docs/gl.md): 5 words of each bank a triangle.
    c.batch_limit = std::min<std::size_t>(gv::max_triangles, (static_cast<std::size_t>(raster::bank_words) - texture_region_words) /
                                                                 raster::triangle_layout<gv>::groups);
    c.texture_region_words = texture_region_words;
    c.triangle_words = raster::triangle_layout<gv>::words;
    c.colour_scale = frame_colour_scale;
    return c;
  }();
  return k;
}

std::unique_ptr<board_link> make_gv_link(const std::string& view, bool overlap) {
  if (view == "csim") return std::make_unique<csim_link>(overlap);
  if (view == "cycle") return std::make_unique<hardware_link>(false);
  if (view == "rtl") return std::make_unique<hardware_link>(true);
  throw std::invalid_argument("TAILOR_VIEW: unknown view '" + view + "' (csim, cycle or rtl)");
}

}  // namespace tailor::gl
