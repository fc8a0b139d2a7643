// The views of the ir configuration behind the driver's board interface: GL's triangles as
// grey (their colours' luminance) through the infrared pipeline's span buffer, in the untimed
// C-sim, the cycle model and the Verilated RTL on the board model (tb::run_frame).
#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include "Vraster_ir_adapter.hpp"
#include "gl/board_link.hpp"
#include "host/quantise.hpp"
#include "host/snapped_planes.hpp"
#include "host/to_fixed.hpp"
#include "raster/csim.hpp"
#include "raster/packing.hpp"
#include "raster/tops.hpp"
#include "tb/cosim.hpp"
#include "tb/raster_run.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::gl {

namespace {

using ir = raster::ir_config;
using V = hls::value_domain;
using counts = raster::counts<ir, V>;
constexpr long long max_counts = (1LL << ir::pixel_bits) - 1;

// The textures' region of bank M0: from word 2^18 to the bank's end, past the triangle list
// (docs/banks.md, the infrared map).
constexpr std::uint32_t texture_region_base = 1u << 18;
constexpr std::uint32_t texture_region_words = static_cast<std::uint32_t>(raster::bank_words) - texture_region_base;

// Rec. 601 luma, the weights a grey camera of RGB light has (gl_compare --grey uses the same).
double luminance(double r, double g, double b) { return 0.299 * r + 0.587 * g + 0.114 * b; }
std::uint8_t luminance8(const std::uint8_t* rgb) {
  return static_cast<std::uint8_t>(std::lround(luminance(rgb[0], rgb[1], rgb[2])));
}

// Counts to the 8-bit grey GL reads back, rounded: two pixels a word, 16-bit slots.
const std::vector<std::array<std::uint8_t, 3>>& widened_counts() {
  static const auto table = [] {
    std::vector<std::array<std::uint8_t, 3>> t(std::size_t{1} << 16);
    for (std::size_t v = 0; v < t.size(); ++v) {
      const auto g = static_cast<std::uint8_t>(std::lround(static_cast<double>(std::min<std::size_t>(v, max_counts)) * 255.0 / max_counts));
      t[v] = {g, g, g};
    }
    return t;
  }();
  return table;
}

// One link for every view. A span buffer resolves a frame's triangles together: the hardware
// views keep the frame's list until the frame is read, then draw it; the C-sim sets up and
// inserts each triangle as it comes and fills the frame where it is read. It does so on the
// program's thread: a thread of its own (as gv's) made the ir128 benchmark slower, 1,270 to
// 1,370 fps against 1,500 to 1,540, since a frame of a few hundred triangles is over before
// the thread's wake-ups pay (docs/gl.md, TAILOR_OVERLAP).
class ir_link final : public board_link {
 public:
  explicit ir_link(std::string view) : view_(std::move(view)) {
    job_.texture_base = texture_region_base;
    job_.texture_words.assign(texture_region_words, 0);
    job_.constants.tau_far = hls::uint<11>(1024);  // transmittance 1: no depth cue (docs/gl.md)
    if (view_ == "cycle" || view_ == "rtl") {
      design_ = raster::trace_raster_top<ir, false>();
      ports_ = tb::port_names::of(design_);
      reset_ = tb::reset_to_fill_pipelines(design_);
      if (view_ == "rtl") {
        device_ = std::make_unique<tb::rtl_view<Vraster_ir_adapter>>();
      } else {
        device_ = std::make_unique<tb::value_view>(raster::make_raster_top_model<ir, false>());
      }
    } else if (view_ != "csim") {
      throw std::invalid_argument("TAILOR_VIEW: unknown view '" + view_ + "' (csim, cycle or rtl)");
    }
    sim_.begin();
    pack({});
  }

  const link_configuration& configuration() const override { return ir_link_configuration(); }
  std::string view() const override { return view_; }
  std::uint32_t texture_words(int width, int height) const override {
    return static_cast<std::uint32_t>((static_cast<std::size_t>(width) * static_cast<std::size_t>(height) + 3) / 4);
  }
  // Texels as 8-bit luminance, packed as the infrared scenes' are (host::append_texel_words).
  std::uint32_t write_texture(std::uint32_t first, const std::uint8_t* rgba, int width, int height) override {
    const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    luma_.resize(texels);
    for (std::size_t i = 0; i < texels; ++i) luma_[i] = luminance8(&rgba[4 * i]);
    upload_.clear();
    host::append_texel_words(luma_.data(), texels, upload_);
    if (first + upload_.size() > texture_region_words) throw std::out_of_range("ir link: texture words past the texture region");
    std::copy(upload_.begin(), upload_.end(), job_.texture_words.begin() + first);
    dirty_ = true;
    return static_cast<std::uint32_t>(upload_.size());
  }
  void clear(bool colour, const std::array<double, 3>& background, bool) override {
    if (!colour) return;  // no depth buffer: each frame's list resolves itself
    sim_.begin();
    frame_triangles_ = 0;
    job_.triangles.clear();
    job_.constants.sky = counts(host::round_clamp(luminance(background[0], background[1], background[2]) * max_counts, 0, max_counts));
    dirty_ = true;
  }
  bool add(const host::window_triangle& t, const texture_place* texture, quantise_counts& n) override;
  void draw(raster::depth_func, bool) override {}  // the frame's list grows; drawn when read
  batch_result drawn() override {
    render();
    return std::exchange(drawn_, {});
  }
  frame_words frame() override {
    render();
    return {&words_, ir::width / 2, 2, 16, &widened_counts()};
  }
  bool depth(int, int, std::vector<std::uint16_t>&) override { return false; }

 private:
  void render() {
    if (!dirty_) return;
    dirty_ = false;
    batch_result r;
    if (device_ == nullptr) {
      const auto n = sim_.fill(job_, pixels_);
      for (const auto& [name, value] : {std::pair{"triangles", n.triangles}, {"spans", n.spans}, {"spans_dropped", n.spans_dropped},
                                        {"visible_spans", n.visible_spans}, {"pixels", n.pixels}, {"textured_pixels", n.textured_pixels}}) {
        r.status[name] = static_cast<std::uint64_t>(value);
      }
    } else {
      const auto image = tb::prepare(job_, tb::partition::all_hardware);
      const auto run = tb::run_frame(*device_, ports_, image, reset_);
      if (!run.finished) throw std::runtime_error("the " + view_ + " view did not finish the frame");
      pixels_ = run.frame;
      r.cycles = run.cycles;
      r.status = run.status;
      r.command_words = image.command_words;
      const auto at = [&](const char* k) { return r.status.count(k) != 0 ? r.status.at(k) : 0; };
      r.limiting_stage = at("build_cycles") >= at("fill_cycles") ? "setup" : "fill";
    }
    r.status["fragments"] = r.status["pixels"];
    r.status["pixels_written"] = r.status["pixels"];
    pack(pixels_);
    drawn_ += r;
  }
  // The frame's pixels two a word, the first in the low half.
  void pack(const std::vector<std::uint16_t>& pixels) {
    words_.assign(static_cast<std::size_t>(ir::width) * ir::height / 2, 0);
    for (std::size_t i = 0; i < pixels.size(); ++i) words_[i / 2] |= std::uint32_t{pixels[i]} << (16 * (i % 2));
  }

  std::string view_;
  raster::frame_job<ir> job_;  // the hardware views' list; every view's textures and constants
  std::size_t frame_triangles_ = 0;
  raster::input_triangle<ir, V> fixed_;
  std::vector<std::uint8_t> luma_;      // a texture's texels being uploaded
  std::vector<std::uint32_t> upload_;   // and their words
  bool dirty_ = false;  // the list, the textures or the sky changed since the frame was drawn
  batch_result drawn_;
  std::vector<std::uint16_t> pixels_;
  std::vector<std::uint32_t> words_;
  raster::csim<ir> sim_;
  hls::net::design design_;
  tb::port_names ports_;
  int reset_ = 0;
  std::unique_ptr<tb::view> device_;  // cycle or rtl; null for the C-sim
};

bool ir_link::add(const host::window_triangle& tri, const texture_place* texture, quantise_counts& n) {
  if (frame_triangles_ >= configuration().batch_limit) {
    ++n.over_limit;
    return false;
  }
  constexpr long long uv_max = (1LL << (raster::formats<ir>::uv - 1)) - 1;
  constexpr double uv_unit = 1 << raster::formats<ir>::uv_frac;
  auto& f = fixed_;
  f.shading = raster::triangle_shading<ir, V>{};
  // u and v interpolated in the window (affine): each vertex's own.
  auto u_of = [](const host::window_vertex& w) { return w.q > 0 ? w.uv_q.x / w.q : 0.0; };
  auto v_of = [](const host::window_vertex& w) { return w.q > 0 ? w.uv_q.y / w.q : 0.0; };
  double u_offset = 0, v_offset = 0;
  if (texture != nullptr) {
    if (tri.filter == host::texture_filter::bilinear) warn_once("linear texture filters: the ir configuration samples the nearest texel");
    if (tri.wrap != host::texture_wrap::repeat || (tri.wrap_v != host::texture_wrap::repeat && texture->height > 1)) {
      warn_once("GL_CLAMP: the ir configuration's textures repeat");
    }
    // Repeat: u and v near zero by whole texture sizes.
    u_offset = std::floor(std::min({u_of(tri.v[0]), u_of(tri.v[1]), u_of(tri.v[2])}) / texture->width) * texture->width;
    v_offset = std::floor(std::min({v_of(tri.v[0]), v_of(tri.v[1]), v_of(tri.v[2])}) / texture->height) * texture->height;
    f.shading.textured = hls::uint<1>(1);
    f.shading.tex_log2_width = hls::uint<4>(host::log2_of(texture->width));
    f.shading.tex_log2_height = hls::uint<4>(host::log2_of(texture->height));
    f.shading.tex_base = hls::uint<20>(texture_region_base + texture->base);
  }
  long long sx[3], sy[3];
  for (int k = 0; k < 3; ++k) {
    sx[k] = host::subpixels<ir>(tri.v[k].x);
    sy[k] = host::subpixels<ir>(tri.v[k].y);
  }
  const long long twice_area = host::subpixel_twice_area(sx, sy);
  const host::snapped_planes planes(tri, sx, sy, twice_area, 1 << ir::subpixel_bits);
  const auto q = planes.at([](const host::window_vertex& w) { return w.q; });
  const auto grey = planes.at([](const host::window_vertex& w) { return luminance(w.colour.r, w.colour.g, w.colour.b); });
  const auto u = planes.at([&](const host::window_vertex& w) { return u_of(w) - u_offset; });
  const auto v = planes.at([&](const host::window_vertex& w) { return v_of(w) - v_offset; });
  raster::tri_vertex<ir, V>* out[3] = {&f.v0, &f.v1, &f.v2};
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    auto& o = *out[k];
    o.x = hls::sint<ir::coord_bits>(sx[k]);
    o.y = hls::sint<ir::coord_bits>(sy[k]);
    auto attribute = [&](int a, double value, long long lo, long long hi) {
      o.a[static_cast<std::size_t>(a)] = hls::sint<raster::attribute_width>(host::round_clamp(value, lo, hi));
    };
    attribute(raster::attr_q, q[i] * 16777216.0, 0, (1 << 24) - 1);
    attribute(raster::attr_intensity, grey[i] * max_counts, 0, max_counts);
    attribute(raster::attr_u, u[i] * uv_unit, -uv_max - 1, uv_max);
    attribute(raster::attr_v, v[i] * uv_unit, -uv_max - 1, uv_max);
    for (int a : {raster::attr_rx, raster::attr_ry, raster::attr_rz}) attribute(a, 0, 0, 0);  // no heat source
  }
  if (twice_area <= 0) {
    ++n.degenerate;
    return false;
  }
  if (!host::bounds_hold_a_pixel_centre<ir>(sx, sy)) {
    ++n.no_pixel;
    return false;
  }
  ++frame_triangles_;
  if (device_ != nullptr) {
    job_.triangles.push_back(f);
  } else {
    sim_.add(f);
  }
  dirty_ = true;
  return true;
}

}  // namespace

const link_configuration& ir_link_configuration() {
  static const link_configuration k = [] {
    link_configuration c;
    c.name = ir::name;
    c.purpose = "grey: 128x128 grey14, span buffer, the colours' luminance, affine nearest texture";
    c.width = ir::width;
    c.height = ir::height;
    c.subpixel_bits = ir::subpixel_bits;
    c.channel_bits = 8;
    c.grey = true;
    c.max_texture_side = 256;  // u and v address 8 bits of texels
    c.whole_frame = true;
    c.batch_limit = ir::max_triangles;
    c.texture_region_words = texture_region_words;
    c.triangle_words = static_cast<int>(raster::pack(raster::input_triangle<ir, V>{}).size());
    return c;
  }();
  return k;
}

std::unique_ptr<board_link> make_ir_link(const std::string& view) { return std::make_unique<ir_link>(view); }

}  // namespace tailor::gl
