// Configurations of the rasteriser as data: a `configuration` value names every choice, and
// `configured<spec>` is the type the blocks take, with every width derived from the value.
#pragma once

#include <algorithm>
#include <type_traits>

#include "hls/ram.hpp"
#include "hls/types.hpp"
#include "raster/pixel_format.hpp"
#include "raster/shading_unit.hpp"

namespace tailor::raster {

// How hidden surfaces are removed: a span buffer (one fill per visible span, no overdraw) or
// a depth buffer in its own bank (read, compare and write per pixel).
enum class hidden_surface : int { span_buffer, depth_buffer };
// The shading model: point-source heat with depth cueing (infrared), or colour interpolated
// from per-vertex lighting (Gouraud).
enum class shading_model : int { infrared, gouraud };
// Texture mapping: none; affine (interpolated u, v) nearest; or perspective-correct (u/w,
// v/w and 1/w interpolated, divided per pixel) with nearest or bilinear sampling.
enum class texture_mode : int { none, affine_nearest, perspective_nearest, perspective_bilinear };
// Polygon setup: pipelined, one triangle a cycle; or one micro-step a cycle through one
// shared multiplier.
enum class setup_variant : int { parallel, serial };
// Where setup and span insertion run by default: in the FPGA, or on the host (the paper's
// small-FPGA case). Both run from the same source; this is the configuration's default.
enum class partition : int { fpga, host };

// Pixels in the frame banks: grey with `grey` bits, or RGB(A) with bits per channel.
struct pixel_spec {
  int grey = 0;
  int red = 0, green = 0, blue = 0, alpha = 0;

  constexpr bool is_grey() const { return grey > 0; }
  constexpr int bits() const { return grey + red + green + blue + alpha; }
  // Pixels of one 32-bit bank word: each takes a slot of 8, 16 or 32 bits (pixel_format.hpp).
  constexpr int per_word() const { return bits() <= 8 ? 4 : bits() <= 16 ? 2 : 1; }
};
inline constexpr pixel_spec grey14_pixels{.grey = 14};
inline constexpr pixel_spec rgb555_pixels{.red = 5, .green = 5, .blue = 5};
inline constexpr pixel_spec rgb565_pixels{.red = 5, .green = 6, .blue = 5};
inline constexpr pixel_spec rgba8888_pixels{.red = 8, .green = 8, .blue = 8, .alpha = 8};

// The pixel format type (raster/pixel_format.hpp) of a configuration's pixels.
namespace detail {
template <pixel_spec P, bool Grey = P.is_grey(), bool Alpha = (P.alpha > 0)>
struct format_of_spec {
  using type = rgb_format<P.red, P.green, P.blue>;
};
template <pixel_spec P, bool Alpha>
struct format_of_spec<P, true, Alpha> {
  using type = grey_format<P.grey>;
};
template <pixel_spec P>
struct format_of_spec<P, false, true> {
  using type = rgba_format<P.red, P.green, P.blue, P.alpha>;
};
}  // namespace detail
template <pixel_spec P>
using pixel_format_of = typename detail::format_of_spec<P>::type;

// Fraction bits below each attribute group's unit, chosen apart: the paper's "decoupled
// quality of lighting and texture interpolation".
struct fraction_spec {
  int colour = 9;   // intensity, colour channels, heat offsets
  int texture = 9;  // texel coordinates (u, v, or u/w and v/w)
  int depth = 9;    // q = near/w, and depth
};

// Which of the board's four banks (M0..M3) holds what. Frame pixels start at `frame` and
// take `frame_banks` consecutive banks.
struct bank_spec {
  int commands = 0;
  int texture = 0;
  int depth = -1;  // none with a span buffer
  int frame = 1;
  int frame_banks = 3;
};

// One configuration: every choice a user makes, as a value.
struct configuration {
  const char* name;
  int width, height;  // frame, pixels
  pixel_spec pixel;
  int subpixel_bits;  // vertex coordinates: 1 / 2^S pixel
  int guard_bits;     // vertex coordinates span [-2^G, 2^G) pixels
  fraction_spec fraction;
  hidden_surface hidden;
  int depth_bits;  // depth buffer: 16 or 24; 0 with a span buffer
  shading_model shading;
  texture_mode texture;
  setup_variant setup;
  int lanes;  // pixels filled a cycle
  bank_spec banks;
  partition split;
  int db_entries;     // span buffer: visible spans a line holds
  int insert_units;   // span buffer: insertion units, lines interleaved
  int triangle_bits;  // triangle ids; the largest id is the background
};

// The board: four banks of 512K 32-bit words, one access a cycle each.
inline constexpr int bank_count = 4;
inline constexpr int bank_address_bits = 19;
inline constexpr long bank_words = 1L << bank_address_bits;

// Every rule a configuration must keep, with the reason, checked when its type is made (so
// a combination that cannot work does not compile, and the message says why).
template <const configuration& K>
consteval bool check_configuration() {
  static_assert(K.width >= 8 && K.height >= 8 && K.width <= 2048 && K.height <= 2048,
                "configuration: the frame must be 8 to 2048 pixels on each side");
  static_assert(K.pixel.is_grey() != (K.pixel.red + K.pixel.green + K.pixel.blue > 0),
                "configuration: a pixel is grey or RGB(A), not both and not neither");
  static_assert(K.pixel.bits() <= 32, "configuration: a pixel must fit one 32-bit bank word");
  static_assert(K.pixel.grey <= 16 && K.pixel.red <= 10 && K.pixel.green <= 10 && K.pixel.blue <= 10 &&
                    K.pixel.alpha <= 8,
                "configuration: channels are at most 16 bits (grey), 10 (colour) and 8 (alpha)");
  static_assert(K.pixel.alpha == 0 || !K.pixel.is_grey(), "configuration: alpha needs an RGB pixel");
  static_assert(K.subpixel_bits >= 2 && K.subpixel_bits <= 8, "configuration: 2 to 8 sub-pixel bits");
  static_assert((1 << K.guard_bits) >= K.width && (1 << K.guard_bits) >= K.height,
                "configuration: the guard band 2^G must cover the frame (larger frames need more guard bits)");
  static_assert(K.fraction.colour >= 4 && K.fraction.colour <= 16 && K.fraction.texture >= 4 &&
                    K.fraction.texture <= 16 && K.fraction.depth >= 4 && K.fraction.depth <= 16,
                "configuration: 4 to 16 fraction bits per attribute group");
  static_assert(K.hidden == hidden_surface::span_buffer ? K.depth_bits == 0
                                                        : (K.depth_bits == 16 || K.depth_bits == 24),
                "configuration: a depth buffer has 16 or 24 bits; a span buffer has none (depth_bits 0)");
  static_assert(K.hidden == hidden_surface::span_buffer ? K.banks.depth == -1 : K.banks.depth >= 0,
                "configuration: a depth buffer needs a bank of its own (banks.depth), a span buffer none");
  static_assert(K.lanes >= 1 && K.lanes <= 8, "configuration: 1 to 8 fill lanes");
  static_assert(K.hidden == hidden_surface::span_buffer || K.lanes <= K.pixel.per_word(),
                "configuration: a depth buffer reads and writes its bank per pixel, so at most one bank word "
                "of pixels a cycle (lanes <= pixels per word)");
  static_assert(K.lanes % K.pixel.per_word() == 0 || K.lanes < K.pixel.per_word(),
                "configuration: the lanes fill whole bank words");
  static_assert(K.banks.commands >= 0 && K.banks.commands < bank_count && K.banks.texture >= 0 &&
                    K.banks.texture < bank_count && K.banks.depth < bank_count && K.banks.frame >= 0 &&
                    K.banks.frame_banks >= 1 && K.banks.frame + K.banks.frame_banks <= bank_count,
                "configuration: banks are M0..M3");
  static_assert(K.banks.depth < K.banks.frame || K.banks.depth >= K.banks.frame + K.banks.frame_banks,
                "configuration: the depth bank cannot also hold frame pixels");
  static_assert(static_cast<long>(K.width) * K.height <= bank_words * K.pixel.per_word() * K.banks.frame_banks,
                "configuration: the frame does not fit its banks (512K words each)");
  static_assert(K.triangle_bits >= 4 && K.triangle_bits <= 16, "configuration: 4 to 16 triangle id bits");
  static_assert(K.hidden == hidden_surface::depth_buffer || (K.db_entries >= 2 && K.insert_units >= 1),
                "configuration: a span buffer needs entries per line and insertion units");
  return true;
}

// The shading unit of a configuration that names none: its counts are its grey pixels. (A
// configuration with colour pixels and Gouraud shading has no counts; this only sizes the
// records' heat field, which it leaves zero.)
template <const configuration& K>
using builtin_shading_unit = grey_counts<K.pixel.is_grey() ? K.pixel.grey : K.pixel.bits()>;

// The type of a configuration: its choices, its shading unit (raster/shading_unit.hpp), and
// every width derived from them.
template <const configuration& K, class Shader = builtin_shading_unit<K>>
struct configured {
  static_assert(check_configuration<K>());
  static_assert(shading_unit<Shader>, "configuration: the shading unit does not keep the contract of raster/shading_unit.hpp");
  static_assert(K.shading != shading_model::infrared || std::is_same_v<typename Shader::format, pixel_format_of<K.pixel>>,
                "configuration: infrared shading makes sensor counts, which need a grey pixel format, or a shading "
                "unit that maps them to the configuration's pixel format (docs/raster.md, \"Writing a shading unit of "
                "your own\")");
  static constexpr const configuration& spec = K;
  // Maps the fill's counts to the frame's pixels (the built-in: the counts are grey pixels).
  using shader = Shader;
  static constexpr int count_bits = Shader::count_bits;  // sensor counts of the infrared model
  static constexpr const char* name = K.name;
  static constexpr int width = K.width;
  static constexpr int height = K.height;
  static constexpr int subpixel_bits = K.subpixel_bits;
  static constexpr int guard_bits = K.guard_bits;
  static constexpr int pixel_bits = K.pixel.bits();
  using pixel_format = pixel_format_of<K.pixel>;
  static_assert(pixel_format::pixels_per_word == K.pixel.per_word());
  static constexpr int lanes = K.lanes;
  static constexpr int db_entries = K.db_entries;
  static constexpr int insert_units = K.insert_units;
  static constexpr int triangle_bits = K.triangle_bits;
  static constexpr int max_triangles = (1 << triangle_bits) - 1;
  // The datapath's planes carry the most fraction bits any attribute group asks for.
  static constexpr int frac_bits = std::max({K.fraction.colour, K.fraction.texture, K.fraction.depth});

  // Derived widths.
  static constexpr int x_bits = hls::clog2(width);
  static constexpr int y_bits = hls::clog2(height);
  static constexpr int coord_bits = 1 + guard_bits + subpixel_bits;  // signed sub-pixel coordinate
  static constexpr int groups_per_line = (width + lanes - 1) / lanes;
  static constexpr int group_bits = hls::clog2(groups_per_line);
  static constexpr int lane_bits = hls::clog2(lanes) + 1;  // a lane index, or a count of lanes
};

// The infrared case study of Styles & Luk: 128x128 grey14, 9 interpolation fraction bits,
// six pixels a cycle across three banks, span-buffer hidden-surface removal.
inline constexpr configuration ir_spec{
    .name = "ir",
    .width = 128,
    .height = 128,
    .pixel = grey14_pixels,
    .subpixel_bits = 6,
    .guard_bits = 9,
    .fraction = {.colour = 9, .texture = 9, .depth = 9},
    .hidden = hidden_surface::span_buffer,
    .depth_bits = 0,
    .shading = shading_model::infrared,
    .texture = texture_mode::affine_nearest,
    .setup = setup_variant::parallel,
    .lanes = 6,  // 2 pixels a bank word, 3 banks
    .banks = {.commands = 0, .texture = 0, .depth = -1, .frame = 1, .frame_banks = 3},
    .split = partition::fpga,
    .db_entries = 64,
    .insert_units = 8,
    .triangle_bits = 10,
};
struct ir_config : configured<ir_spec> {};

// The geometric-visualisation case study: 512x384 RGB555, 16 fraction bits, a 16-bit depth
// buffer, Gouraud colour from per-vertex directional light, perspective-correct bilinear
// texture from its own bank, one pixel a cycle.
inline constexpr configuration gv_spec{
    .name = "gv",
    .width = 512,
    .height = 384,
    .pixel = rgb555_pixels,
    .subpixel_bits = 6,
    .guard_bits = 10,
    .fraction = {.colour = 16, .texture = 16, .depth = 16},
    .hidden = hidden_surface::depth_buffer,
    .depth_bits = 16,
    .shading = shading_model::gouraud,
    .texture = texture_mode::perspective_bilinear,
    .setup = setup_variant::parallel,
    .lanes = 2,  // a bank word of RGB555 pixels, one depth word (two 16-bit depths) read and written
    .banks = {.commands = 0, .texture = 1, .depth = 2, .frame = 3, .frame_banks = 1},
    .split = partition::fpga,
    .db_entries = 0,
    .insert_units = 0,
    .triangle_bits = 16,
};
struct gv_config : configured<gv_spec> {};

// The geometric visualisation at GL's own precision: the same pipeline with RGBA8888 pixels
// (one a bank word), a 24-bit depth buffer (one depth a word, its frame tag in the word) and
// RGBA8888 texels, for programs that are compared with Mesa channel for channel. A written
// pixel costs the depth bank two accesses, so it fills a pixel every two cycles where gv fills one.
inline constexpr configuration gv32_spec{
    .name = "gv32",
    .width = 512,
    .height = 384,
    .pixel = rgba8888_pixels,
    .subpixel_bits = 8,  // llvmpipe's grid, 1/256 pixel
    .guard_bits = 10,
    .fraction = {.colour = 16, .texture = 16, .depth = 16},
    .hidden = hidden_surface::depth_buffer,
    .depth_bits = 24,
    .shading = shading_model::gouraud,
    .texture = texture_mode::perspective_bilinear,
    .setup = setup_variant::parallel,
    .lanes = 1,  // a bank word is one pixel, and one 24-bit depth
    .banks = {.commands = 0, .texture = 1, .depth = 2, .frame = 3, .frame_banks = 1},
    .split = partition::fpga,
    .db_entries = 0,
    .insert_units = 0,
    .triangle_bits = 16,
};
struct gv32_config : configured<gv32_spec> {};

// Vertex attributes enter setup in one common signed width (their own fraction bits:
// docs/raster.md, "Formats").
inline constexpr int attribute_width = 26;

// Fixed-point formats shared by every stage (raw integer widths and their fraction bits),
// each derived from the configuration (docs/raster.md, "Formats").
template <class C>
struct formats {
  static constexpr int S = C::subpixel_bits;
  static constexpr int F = C::frac_bits;
  static constexpr int coord = C::coord_bits;  // vertex x, y: sint, S fraction bits
  static constexpr int line = coord - S + 2;   // a vertex's line (rounded up to a centre), one past it
  static constexpr int record_line = line - 1; // lines of a setup record, clamped to the frame
  static constexpr int depth = 24;             // q = near/w: uint, 24 fraction bits
  static constexpr int uv = 18, uv_frac = 8;   // texel coordinates: sint, 8 fraction bits
  static constexpr int r = 18, r_frac = 12;    // heat offset components: sint, 12 fraction bits
  static constexpr int weight_frac = 24;       // barycentric gradients per pixel
  static constexpr int weight = weight_frac + 10;  // the same, sint: slivers saturate beyond 2^9
  // Attribute gradients per pixel: sint, F fraction bits; up to half an attribute's range
  // per pixel, beyond which they saturate.
  static constexpr int gradient = attribute_width + F - 1;
  static constexpr int products = (attribute_width + 1) + weight + 1;  // a gradient's two products, summed
  static constexpr int offset = gradient + coord;  // gradient x (pixel centre - vertex), twice: modulo 2^offset
  // Attribute values at pixel (0, 0): sint, F fraction bits; a plane evaluated anywhere in
  // the guard band stays in range.
  static constexpr int plane = gradient + coord + 2;
  static constexpr int edge_frac = 16;              // edge x: sub-pixels with 16 more fraction bits
  static constexpr int edge_x = coord + edge_frac + 2;
  static constexpr int slope_per_subpixel = coord + edge_frac;  // edge x per sub-pixel of y
  static constexpr int slope = slope_per_subpixel + S + 2;      // edge x step per line (same units)
  static constexpr int recip_frac = 30;        // reciprocal mantissa: (0.5, 1], 30 fraction bits
};

// Sensor counts of the infrared model, as many bits as the configuration's shading unit takes.
template <class C, class D>
using counts = hls::uint<C::count_bits, D>;

}  // namespace tailor::raster
