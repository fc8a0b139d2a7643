// The views of the gv configuration behind the driver's board interface: the untimed C-sim,
// and the cycle model and Verilated RTL on the board model (tb::colour_session).
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>
#include <utility>

#include "Vcolour_raster_gv_adapter.hpp"
#include "gl/board_link.hpp"
#include "raster/colour_top.hpp"
#include "tb/colour_run.hpp"
#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::gl {

namespace {

using V = hls::value_domain;
using triangles = std::vector<raster::input_triangle<gv, V>>;

void check_region(std::uint32_t first, std::size_t words) {
  if (first + words > texture_region_words) {
    throw std::out_of_range("board link: texture words " + std::to_string(first) + " .. " + std::to_string(first + words) +
                            " are past the texture region's " + std::to_string(texture_region_words));
  }
}

// The C-sim keeps the frame and the depth buffer between batches, as the board's banks do.
// With overlap, a thread of its own carries out the commands in order while the host goes on
// with its geometry; the host waits for it where it reads the board.
class csim_link final : public board_link {
 public:
  explicit csim_link(bool overlap) {
    job_.texture_words.assign(texture_region_words, 0);
    raster::colour_csim<gv>::clear_colour({0, 0, 0}, frame_);
    if (overlap) worker_ = std::thread([this] { serve(); });
  }
  ~csim_link() override {
    if (!worker_.joinable()) return;
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    worker_.join();
  }
  std::string view() const override { return "csim"; }
  void write_texture_words(std::uint32_t first, std::span<const std::uint32_t> words) override {
    check_region(first, words.size());
    command c{.kind = command::texture, .first = first};
    c.words.assign(words.begin(), words.end());
    submit(std::move(c));
  }
  void clear(bool colour, const std::array<int, 3>& background, bool depth) override {
    submit(command{.kind = command::clear, .colour = colour, .depth = depth, .background = background});
  }
  void draw(triangles& t, raster::depth_func depth, bool depth_write) override {
    command c{.kind = command::draw, .func = depth, .depth_write = depth_write};
    c.list.swap(t);
    {
      std::lock_guard lock(mutex_);
      if (!spare_.empty()) {
        t.swap(spare_.back());
        spare_.pop_back();
      }
    }
    submit(std::move(c));
  }
  // Parts small enough that the thread starts drawing soon after the host starts a batch.
  std::size_t part_size() const override { return worker_.joinable() ? 256 : 0; }
  batch_result drawn() override {
    std::unique_lock lock(mutex_);
    wait_idle(lock);
    return std::exchange(drawn_, {});
  }
  const std::vector<std::uint32_t>& frame() override {
    drawn_so_far();
    return frame_;
  }
  bool depth(int width, int height, std::vector<std::uint16_t>& out) override {
    drawn_so_far();
    out.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) out[static_cast<std::size_t>(y * width + x)] = sim_.depth_at(x, y);
    }
    return true;
  }

 private:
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
    if (!worker_.joinable()) {
      drawn_ += carry_out(c);
      recycle(c);
      return;
    }
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return queue_.size() < queue_limit; });
    rethrow(lock);
    queue_.push_back(std::move(c));
    lock.unlock();
    wake_.notify_one();
  }

  void serve() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;
      command c = std::move(queue_.front());
      busy_ = true;
      lock.unlock();
      batch_result r;
      std::exception_ptr error;
      try {
        r = carry_out(c);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      queue_.pop_front();
      busy_ = false;
      drawn_ += r;
      if (error && !error_) error_ = error;
      recycle(c);
      idle_.notify_all();
    }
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

  // A drawn list's storage, for the host's next (under the lock, or with no thread).
  void recycle(command& c) {
    if (c.kind != command::draw) return;
    c.list.clear();
    spare_.push_back(std::move(c.list));
  }
  void wait_idle(std::unique_lock<std::mutex>& lock) {
    idle_.wait(lock, [&] { return queue_.empty() && !busy_; });
    rethrow(lock);
  }
  void rethrow(std::unique_lock<std::mutex>&) {
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }
  void drawn_so_far() {
    std::unique_lock lock(mutex_);
    wait_idle(lock);
  }

  // The thread's alone while it runs: the C-sim, its job and the frame.
  raster::colour_csim<gv> sim_;
  raster::colour_frame_job<gv> job_;
  std::vector<std::uint32_t> frame_;

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<command> queue_;  // the front is the one carried out while busy_
  std::vector<triangles> spare_;  // drawn triangle lists, their storage for the host's next
  batch_result drawn_;
  std::exception_ptr error_;
  bool busy_ = false, stopping_ = false;
  std::thread worker_;  // last: it starts once the rest is built
};

template <class D>
using top = raster::colour_top<gv, D>;

// The hardware draws a frame from its start: colour and depth cleared together, then one
// list of triangles with one depth test (control registers). A frame the driver sends as
// one batch after a full clear runs as it is; anything else is refused by name.
class hardware_link final : public board_link {
 public:
  explicit hardware_link(bool rtl) : rtl_(rtl), design_(hls::trace<top>()), ports_(tb::port_names::of(design_)) {
    const int reset = tb::reset_to_fill_pipelines(design_);
    if (rtl_) {
      rtl_view_.emplace();
      session_.emplace(*rtl_view_, ports_, reset);
    } else {
      model_view_.emplace(std::make_unique<top<V>>());
      session_.emplace(*model_view_, ports_, reset);
    }
    job_.texture_words.assign(texture_region_words, 0);
  }
  std::string view() const override { return rtl_ ? "rtl" : "cycle"; }
  void write_texture_words(std::uint32_t first, std::span<const std::uint32_t> words) override {
    check_region(first, words.size());
    std::copy(words.begin(), words.end(), job_.texture_words.begin() + first);
  }
  void clear(bool colour, const std::array<int, 3>& background, bool depth) override {
    if (!colour || !depth) {
      throw std::runtime_error("the " + view() + " view clears colour and depth together, at the start of a frame (docs/gl.md)");
    }
    job_.background = background;
    pending_clear_ = true;
  }
  void draw(triangles& t, raster::depth_func depth, bool depth_write) override {
    if (!pending_clear_) {
      throw std::runtime_error("the " + view() + " view draws a frame in one batch after a clear of colour and depth; this frame "
                               "needs another (a change of depth test or of textures past the bank, docs/gl.md)");
    }
    job_.triangles.swap(t);
    job_.depth_function = depth;
    job_.depth_write = depth_write;
    const auto r = session_->render(job_);
    job_.triangles.swap(t);
    pending_clear_ = false;
    if (!r.finished) throw std::runtime_error("the " + view() + " view did not finish the frame");
    frame_ = r.frame;
    drawn_ += batch_result{r.cycles, r.status, r.command_words};
  }
  batch_result drawn() override { return std::exchange(drawn_, {}); }
  const std::vector<std::uint32_t>& frame() override {
    if (pending_clear_) {
      triangles none;
      draw(none, raster::depth_func::less, true);
    }
    if (frame_.empty()) raster::colour_csim<gv>::clear_colour({0, 0, 0}, frame_);
    return frame_;
  }
  bool depth(int, int, std::vector<std::uint16_t>&) override { return false; }

 private:
  bool rtl_;
  hls::net::design design_;
  tb::port_names ports_;
  std::optional<tb::value_view> model_view_;
  std::optional<tb::rtl_view<Vcolour_raster_gv_adapter>> rtl_view_;
  std::optional<tb::colour_session> session_;
  raster::colour_frame_job<gv> job_;
  std::vector<std::uint32_t> frame_;
  batch_result drawn_;
  bool pending_clear_ = false;
};

}  // namespace

std::unique_ptr<board_link> make_board_link(const std::string& view, bool overlap) {
  if (view == "csim") return std::make_unique<csim_link>(overlap);
  if (view == "cycle") return std::make_unique<hardware_link>(false);
  if (view == "rtl") return std::make_unique<hardware_link>(true);
  throw std::invalid_argument("TAILOR_VIEW: unknown view '" + view + "' (csim, cycle or rtl)");
}

}  // namespace tailor::gl
