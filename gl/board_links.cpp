// The views of the gv configuration behind the driver's board interface: the untimed C-sim,
// and the cycle model and Verilated RTL on the board model (tb::colour_session).
#include <optional>
#include <stdexcept>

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
class csim_link final : public board_link {
 public:
  csim_link() {
    job_.texture_words.assign(texture_region_words, 0);
    raster::colour_csim<gv>::clear_colour({0, 0, 0}, frame_);
  }
  std::string view() const override { return "csim"; }
  void write_texture_words(std::uint32_t first, std::span<const std::uint32_t> words) override {
    check_region(first, words.size());
    std::copy(words.begin(), words.end(), job_.texture_words.begin() + first);
  }
  void clear(bool colour, const std::array<int, 3>& background, bool depth) override {
    if (colour) raster::colour_csim<gv>::clear_colour(background, frame_);
    if (depth) sim_.clear_depth();
  }
  batch_result draw(triangles& t, raster::depth_func depth, bool depth_write) override {
    job_.triangles.swap(t);
    job_.depth_function = depth;
    job_.depth_write = depth_write;
    const auto n = sim_.draw(job_, frame_);
    job_.triangles.swap(t);
    batch_result r;
    r.status = {{"fragments", static_cast<std::uint64_t>(n.fragments)},
                {"pixels_written", static_cast<std::uint64_t>(n.passed)},
                {"texels", static_cast<std::uint64_t>(n.textured)}};
    return r;
  }
  const std::vector<std::uint32_t>& frame() override { return frame_; }
  bool depth(int width, int height, std::vector<std::uint16_t>& out) override {
    out.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) out[static_cast<std::size_t>(y * width + x)] = sim_.depth_at(x, y);
    }
    return true;
  }

 private:
  raster::colour_csim<gv> sim_;
  raster::colour_frame_job<gv> job_;
  std::vector<std::uint32_t> frame_;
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
  batch_result draw(triangles& t, raster::depth_func depth, bool depth_write) override {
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
    return {r.cycles, r.status, r.command_words};
  }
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
  bool pending_clear_ = false;
};

}  // namespace

std::unique_ptr<board_link> make_board_link(const std::string& view) {
  if (view == "csim") return std::make_unique<csim_link>();
  if (view == "cycle") return std::make_unique<hardware_link>(false);
  if (view == "rtl") return std::make_unique<hardware_link>(true);
  throw std::invalid_argument("TAILOR_VIEW: unknown view '" + view + "' (csim, cycle or rtl)");
}

}  // namespace tailor::gl
