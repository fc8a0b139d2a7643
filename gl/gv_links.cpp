// The views of the colour configurations (gv, gv32) behind the driver's board interface: the
// untimed C-sim, and the cycle model and Verilated RTL on the board model (tb::colour_session_for).
#include <optional>
#include <stdexcept>
#include <utility>

#include "Vcolour_raster_gv32_adapter.hpp"
#include "Vcolour_raster_gv_adapter.hpp"
#include "gl/board_link.hpp"
#include "gl/frame_colour.hpp"
#include "gl/ordered_worker.hpp"
#include "raster/tops.hpp"
#include "raster/triangle_fetch.hpp"
#include "tb/colour_run.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::gl {

namespace {

using V = hls::value_domain;
template <class C>
using triangles = std::vector<raster::input_triangle<C, V>>;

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
template <class C>
const std::vector<std::array<std::uint8_t, 3>>& widened_slots() {
  using P = typename C::pixel_format;
  static_assert(P::slot_bits <= 16, "widened_slots: a table of every slot value");
  static const auto table = [] {
    std::vector<std::array<std::uint8_t, 3>> t(std::size_t{1} << P::slot_bits);
    for (std::uint32_t v = 0; v < t.size(); ++v) {
      const auto px = raster::unpack_word<P>(v)[0];
      t[v] = {host::widen_channel(px.r.to_uint64(), P::channel_bits[0]), host::widen_channel(px.g.to_uint64(), P::channel_bits[1]),
              host::widen_channel(px.b.to_uint64(), P::channel_bits[2])};
    }
    return t;
  }();
  return table;
}

template <class C>
frame_words words_of(const std::vector<std::uint32_t>& frame) {
  using P = typename C::pixel_format;
  frame_words f{&frame, C::width / P::pixels_per_word, P::pixels_per_word, P::slot_bits};
  if constexpr (P::slot_bits <= 16) {
    f.widened = &widened_slots<C>();
  } else {
    static_assert(P::channel_bits[0] == 8 && P::channel_bits[1] == 8 && P::channel_bits[2] == 8,
                  "words_of: a 32-bit pixel is read back as 8-bit channels");
    f.channel_shift = {P::position(0), P::position(1), P::position(2)};
  }
  return f;
}

// GL colours to the 8-bit channels the configuration's pixels round as GL does (gl/frame_colour.hpp).
template <class C>
std::array<int, 3> channels_of(const std::array<double, 3>& colour) {
  using P = typename C::pixel_format;
  return {frame_channel(colour[0], P::channel_bits[0]), frame_channel(colour[1], P::channel_bits[1]),
          frame_channel(colour[2], P::channel_bits[2])};
}

// Bits of a texel channel in the configuration's texture bank.
template <class C>
constexpr int texel_channel_bits = raster::colour_texel_format<C> == raster::texel_format::rgb555 ? 5 : 8;

template <class C>
const link_configuration& colour_link_configuration();

// What the colour links share: the configuration, the texel format, and the quantisation into
// the list of the next draw (on the host's thread).
template <class C>
class gv_link : public board_link {
 public:
  const link_configuration& configuration() const override { return colour_link_configuration<C>(); }
  std::uint32_t texture_words(int width, int height) const override {
    return static_cast<std::uint32_t>(host::gv_texture_word_count<C>(width, height));
  }
  std::uint32_t write_texture(std::uint32_t first, const std::uint8_t* rgba, int width, int height) override {
    // Texels scaled as vertex colours are: rounded to the texel's bits as GL rounds.
    scaled_.resize(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (std::size_t i = 0; i < scaled_.size(); ++i) scaled_[i] = frame_channel(rgba[i], texel_channel_bits<C>);
    upload_.clear();
    host::append_gv_texture_words<C>(scaled_.data(), width, height, upload_);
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
  triangles<C> pending_;  // added since the last draw

 private:
  raster::input_triangle<C, V> fixed_;
  std::vector<std::uint8_t> scaled_;
  std::vector<std::uint32_t> upload_;
};

// The C-sim keeps the frame and the depth buffer between batches, as the board's banks do.
// With overlap, a thread of its own carries out the commands in order while the host goes on
// with its geometry; the host waits for it where it reads the board.
template <class C>
class csim_link final : public gv_link<C> {
  using gv_link<C>::pending_;

 public:
  explicit csim_link(bool overlap) {
    job_.texture_words.assign(texture_region_words, 0);
    raster::colour_csim<C>::clear_colour({0, 0, 0}, frame_);
    if (overlap) {
      worker_.emplace([this](command& c) { drawn_ += carry_out(c); }, [this](command& c) { recycle(c); }, queue_limit);
    }
  }
  std::string view() const override { return "csim"; }
  void clear(bool colour, const std::array<double, 3>& background, bool depth) override {
    submit(command{.kind = command::clear, .colour = colour, .depth = depth, .background = channels_of<C>(background)});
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
    return words_of<C>(frame_);
  }
  // The depth buffer's top 16 bits.
  bool depth(int width, int height, std::vector<std::uint16_t>& out) override {
    if (worker_) worker_->wait();
    out.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        out[static_cast<std::size_t>(y * width + x)] = static_cast<std::uint16_t>(sim_.depth_at(x, y) >> (C::spec.depth_bits - 16));
      }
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
    triangles<C> list;  // draw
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
        if (c.colour) raster::colour_csim<C>::clear_colour(c.background, frame_);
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
  raster::colour_csim<C> sim_;
  raster::colour_frame_job<C> job_;
  std::vector<std::uint32_t> frame_;
  batch_result drawn_;
  std::vector<triangles<C>> spare_;  // drawn triangle lists, their storage for the host's next
  std::optional<ordered_worker<command>> worker_;  // last: its thread starts once the rest is built
};

// The hardware draws each batch as a list of triangles with one depth test (control
// registers); a batch clears the colour (a new frame) and/or takes a new depth frame where
// the driver cleared them since the batch before, and keeps them otherwise (keep_colour,
// keep_depth), so a frame of several batches is drawn as the C-sim draws it.
template <class C, class Adapter>
class hardware_link final : public gv_link<C> {
  using gv_link<C>::pending_;

 public:
  explicit hardware_link(bool rtl)
      : rtl_(rtl), design_(raster::trace_colour_top<C>()), ports_(tb::port_names::of(design_)) {
    const int reset = tb::reset_to_fill_pipelines(design_);
    if (rtl_) {
      rtl_view_.emplace();
      session_.emplace(*rtl_view_, ports_, reset);
    } else {
      model_view_.emplace(raster::make_colour_top_model<C>());
      session_.emplace(*model_view_, ports_, reset);
    }
    job_.texture_words.assign(texture_region_words, 0);
  }
  std::string view() const override { return rtl_ ? "rtl" : "cycle"; }
  void clear(bool colour, const std::array<double, 3>& background, bool depth) override {
    if (colour) {
      job_.background = channels_of<C>(background);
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
    if (frame_.empty()) raster::colour_csim<C>::clear_colour({0, 0, 0}, frame_);
    return words_of<C>(frame_);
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
  std::optional<tb::rtl_view<Adapter>> rtl_view_;
  std::optional<tb::colour_session_for<C>> session_;
  raster::colour_frame_job<C> job_;
  std::vector<std::uint32_t> frame_;
  batch_result drawn_;
  bool started_ = false;                            // a batch has run since reset
  bool clear_colour_ = false, clear_depth_ = false;  // cleared since the last batch
};


template <class C>
const link_configuration& colour_link_configuration() {
  using P = typename C::pixel_format;
  static const link_configuration k = [] {
    link_configuration c;
    c.name = C::name;
    c.purpose = "colour: " + std::to_string(C::width) + "x" + std::to_string(C::height) + " " + P::name() + ", " +
                std::to_string(C::spec.depth_bits) + "-bit depth buffer, Gouraud, perspective-correct bilinear texture (" +
                raster::format_name(raster::colour_texel_format<C>) + " texels)";
    c.width = C::width;
    c.height = C::height;
    c.subpixel_bits = C::subpixel_bits;
    c.channel_bits = P::channel_bits[0];
    c.depth_buffer = true;
    c.perspective_texture = c.bilinear = c.clamp = true;
    c.max_texture_side = 1024;
    // A batch's triangle list must fit in the banks past the texture region (docs/banks.md,
    // docs/gl.md): 5 words of each bank a triangle.
    c.batch_limit = std::min<std::size_t>(C::max_triangles, (static_cast<std::size_t>(raster::bank_words) - texture_region_words) /
                                                                raster::triangle_layout<C>::groups);
    c.texture_region_words = texture_region_words;
    c.triangle_words = raster::triangle_layout<C>::words;
    c.colour_scale = frame_colour_scale(P::channel_bits[0]);
    return c;
  }();
  return k;
}

template <class C, class Adapter>
std::unique_ptr<board_link> make_colour_link(const std::string& view, bool overlap) {
  if (view == "csim") return std::make_unique<csim_link<C>>(overlap);
  if (view == "cycle") return std::make_unique<hardware_link<C, Adapter>>(false);
  if (view == "rtl") return std::make_unique<hardware_link<C, Adapter>>(true);
  throw std::invalid_argument("TAILOR_VIEW: unknown view '" + view + "' (csim, cycle or rtl)");
}

}  // namespace

const link_configuration& gv_link_configuration() { return colour_link_configuration<raster::gv_config>(); }
const link_configuration& gv32_link_configuration() { return colour_link_configuration<raster::gv32_config>(); }

std::unique_ptr<board_link> make_gv_link(const std::string& view, bool overlap) {
  return make_colour_link<raster::gv_config, Vcolour_raster_gv_adapter>(view, overlap);
}
std::unique_ptr<board_link> make_gv32_link(const std::string& view, bool overlap) {
  return make_colour_link<raster::gv32_config, Vcolour_raster_gv32_adapter>(view, overlap);
}

}  // namespace tailor::gl
