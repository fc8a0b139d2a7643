// The fill unit: one pass over the visible spans of each line, C::lanes pixels a cycle.
//
// A span's triangle is read from the triangle table and its planes evaluated at the span's
// first pixel group (two multiplies per attribute) while the previous span is still being
// filled, so spans follow each other without a bubble. Untextured spans fill a group of
// C::lanes pixels a cycle; textured spans one pixel a cycle (one texel read from bank M0).
// A two-stage shading pipeline makes each pixel's counts, the configuration's shading unit
// (raster/shading_unit.hpp) maps them to the frame's pixels in its own stages (none for the
// built-in grey counts), and two pixels per 32-bit word go to banks M1, M2 ..., with byte
// enables for the pixels a group does not cover. Frame memory map: word y * groups_per_line
// + g of bank 1 + b holds pixels 6g + 2b (bits 15:0) and 6g + 2b + 1.
#pragma once

#include <string>

#include "raster/bank_request.hpp"
#include "raster/pixel_packer.hpp"
#include "raster/span_db.hpp"
#include "raster/shade.hpp"
#include "raster/shading_unit.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct fill_item {
  line_y<C, D> y;
  db_entry<C, D> entry;
  HLS_FIELDS(y, entry)
};

template <class C>
inline constexpr int frame_banks = C::lanes / C::pixel_format::pixels_per_word;

template <class C, class D>
struct fill_span_state {
  fill_item<C, D> item;
  shading_record<C, D> record;
  attribute_values<C, D> lane0;  // at lane 0 of the current group
  hls::uint<1, D> background;
  HLS_FIELDS(item, record, lane0, background)
};

template <class C, class D>
struct shade_input {
  line_y<C, D> y;
  group_index<C, D> group;
  std::array<hls::uint<1, D>, C::lanes> mask;
  std::array<attribute_values<C, D>, C::lanes> values;
  hls::uint<1, D> background;
  hls::uint<1, D> textured;
  hls::uint<2, D> texel_byte;
  counts<C, D> heat;
  HLS_FIELDS(y, group, mask, values, background, textured, texel_byte, heat)
};

// A group's counts (background pixels: the sky's), before the shading unit. (The field is
// `pixel` for the names of its pipeline registers, p2_pixel_0 ..., which the Verilog has had.)
template <class C, class D>
struct shaded_group {
  line_y<C, D> y;
  group_index<C, D> group;
  std::array<hls::uint<1, D>, C::lanes> mask;
  std::array<counts<C, D>, C::lanes> pixel;
  HLS_FIELDS(y, group, mask, pixel)
};

// A group's pixels in the frame's format, after it.
template <class C, class D>
struct frame_group {
  line_y<C, D> y;
  group_index<C, D> group;
  std::array<hls::uint<1, D>, C::lanes> mask;
  std::array<pixel<typename C::pixel_format, D>, C::lanes> pixels;
  HLS_FIELDS(y, group, mask, pixels)
};

template <class C, class D>
struct span_filler : hls::block<D> {
  using bit = hls::uint<1, D>;
  using V = hls::value_domain;
  static constexpr int L = C::lanes;
  static constexpr int groups = C::groups_per_line;
  static_assert(C::spec.hidden == hidden_surface::span_buffer && C::spec.shading == shading_model::infrared &&
                    C::spec.pixel.per_word() == 2 && L % 2 == 0,
                "span_filler: the infrared fill (span buffer, infrared shading, two pixels a word, an even number of lanes)");
  using shader = typename C::shader;  // makes the configuration's pixels (configured<> checks)
  // The counts (products, then the sky), then the shading unit's stages.
  static constexpr int shade_stages = 2 + shader::stages;

  hls::stream_in<fill_item<C, D>> spans{this, "span"};
  hls::in<bit> table_write{this, "table_write"};
  hls::in<triangle_id<C, D>> table_id{this, "table_id"};
  hls::in<shading_record<C, D>> table_data{this, "table_data"};
  hls::in<frame_constants<C, D>> constants{this, "constants"};
  hls::out<bank_request<D>> texture{this, "texture"};
  hls::in<hls::uint<32, D>> texture_rdata{this, "texture_rdata"};
  hls::out<std::array<bank_request<D>, frame_banks<C>>> frame{this, "frame"};
  hls::out<bit> idle{this, "idle"};
  hls::out<hls::uint<32, D>> pixels{this, "pixels"};
  hls::out<hls::uint<32, D>> textured_pixels{this, "textured_pixels"};

  hls::ram<shading_record<C, D>, (1 << C::triangle_bits)> table{this, "table"};
  hls::reg<bit> fetched{this, "fetched", 0_c};  // a span whose record arrives this cycle
  hls::reg<fill_item<C, D>> fetched_item{this, "fetched_item"};
  hls::reg<std::array<fill_span_state<C, D>, 2>> queue{this, "queue"};
  hls::reg<hls::uint<2, D>> queued{this, "queued", 0_c};
  hls::reg<bit> active{this, "active", 0_c};
  hls::reg<fill_span_state<C, D>> current{this, "current"};
  hls::reg<group_index<C, D>> group{this, "group"};
  hls::reg<pixel_x<C, D>> cursor{this, "cursor"};  // textured spans: the next pixel
  hls::reg<bit> staged{this, "staged", 0_c};
  hls::reg<shade_input<C, D>> stage_in{this, "stage_in"};
  hls::reg<hls::uint<32, D>> pixel_count{this, "pixel_count", 0_c};
  hls::reg<hls::uint<32, D>> textured_count{this, "textured_count", 0_c};
  hls::pipeline<D> shading{this, "shading", shade_stages};

  std::string module_name() const override { return std::string("span_filler_") + C::name; }
  std::string source_header() const override { return "raster/fill_unit.hpp"; }
  std::string purpose() const override {
    std::string p = std::to_string(L) + "-lane span fill: planes, texture, point-source heat, depth cue";
    if constexpr (!is_grey_counts<shader>) p += ", then the shading unit " + shader::name();
    return p;
  }
  std::string timing() const override {
    return "one group of " + std::to_string(L) + " pixels a cycle (one pixel on textured spans); frame writes " +
           std::to_string(shade_stages + 1) + " cycles after the group";
  }

  // floor(x / L) for a pixel x, by comparisons against the group boundaries.
  static group_index<C, D> group_of(const pixel_x<C, D>& x) {
    group_index<C, D> g = 0_c;
    for (int k = 1; k < groups; ++k) hls::when(x >= hls::uint<C::x_bits + 1, D>(k * L), [&] { g = group_index<C, D>(k); });
    return g;
  }

 protected:
  void behaviour() override {
    const auto& consts = static_cast<const frame_constants<C, D>&>(constants);

    // Front end: take a span when the queue has room for it, read its triangle.
    const auto occupancy = hls::name(queued + fetched, "occupancy");
    spans.ready = occupancy < 2_c;
    hls::when(table_write, [&] { table.write(table_id, table_data); });
    hls::when(spans.fire(), [&] { table.read(spans.data.entry.tri); });
    fetched.next = spans.fire();
    fetched_item.next = spans.data;

    // The record arrives: evaluate the planes at the span's first group and queue it.
    fill_span_state<C, D> arriving;
    arriving.item = fetched_item;
    arriving.record = table.q();
    arriving.background = fetched_item.entry.tri == hls::constant<background_id<C>>{};
    const auto first_group = hls::name(group_of(fetched_item.entry.x0), "first_group");
    const auto group_x = hls::name(hls::wrap<pixel_x<C, V>>(first_group * hls::constant<L>{}), "first_group_x");
    arriving.lane0 = hls::name(values_at_group<C>(arriving.record.planes, group_x, fetched_item.y, natural_product{}),
                               "arriving_lane0");

    // Emit: one group (or one textured pixel) of the current span a cycle.
    const auto& cur = static_cast<const fill_span_state<C, D>&>(current);
    const auto& e = cur.item.entry;
    const auto last_group = hls::name(group_of(e.x1), "last_group");
    const auto& look = cur.record.shading;
    const bit textured = hls::name(look.textured & !cur.background, "textured");
    shade_input<C, D> out;
    out.y = cur.item.y;
    out.group = group;
    out.background = cur.background;
    out.textured = textured;
    out.heat = look.heat;
    const auto base_x = hls::name(hls::wrap<hls::uint<C::x_bits + 1>>(group * hls::constant<L>{}), "base_x");
    for (int l = 0; l < L; ++l) {
      const hls::scope lane{"lane", l};
      const auto x = hls::name(base_x + hls::uint<C::lane_bits, D>(l), "x");
      const bit inside = hls::name((x >= e.x0) & (x <= e.x1) & (x < hls::constant<C::width>{}), "inside");
      out.mask[l] = inside & (!textured | (x == cursor));
      out.values[l] = hls::name(values_in_lane<C>(cur.lane0, cur.record.planes, l), "value");
    }
    // Textured: the texel of the cursor's pixel, read from bank M0 (data next cycle).
    const auto cursor_lane = hls::name(hls::wrap<hls::uint<C::lane_bits>>(cursor - base_x), "cursor_lane");
    attribute_values<C, D> at_cursor = out.values[0];
    for (int l = 1; l < L; ++l) hls::when(cursor_lane == hls::uint<C::lane_bits, D>(l), [&] { at_cursor = out.values[l]; });
    const auto texel_at = texel_of<C>(at_cursor, look.tex_log2_width, look.tex_log2_height, look.tex_base);
    out.texel_byte = texel_at.byte;
    bank_request<D> tex;
    tex.addr = hls::wrap<hls::uint<bank_address_bits>>(texel_at.word);
    tex.read = active & textured;
    texture = tex;

    hls::name(at_cursor, "at_cursor");
    const bit last_pixel_of_group = hls::name((cursor_lane == hls::constant<L - 1>{}) | (cursor == e.x1), "last_pixel_of_group");
    const bit advance_group = hls::name(!textured | last_pixel_of_group, "advance_group");
    const bit span_done = hls::name(active & (group == last_group) & (!textured | (cursor == e.x1)), "span_done");
    staged.next = active;
    stage_in.next = out;
    hls::when(active & textured, [&] { cursor.next = hls::wrap<pixel_x<C, V>>(cursor + 1_c); });
    hls::when(active & advance_group & !span_done, [&] {
      group.next = hls::wrap<group_index<C, V>>(group + 1_c);
      fill_span_state<C, D> stepped = cur;
      stepped.lane0 = values_step<C>(cur.lane0, cur.record.planes, L);
      current.next = stepped;
    });

    // Queue: the head goes to the emitter when it is free or finishing.
    const auto& q = static_cast<const std::array<fill_span_state<C, D>, 2>&>(queue);
    const bit take = hls::name((queued > 0_c) & (!active | span_done), "take");
    hls::when(active & span_done, [&] { active.next = 0_c; });
    hls::when(take, [&] {
      current.next = q[0];
      group.next = group_of(q[0].item.entry.x0);
      cursor.next = q[0].item.entry.x0;
      active.next = 1_c;
    });
    auto next_queue = q;
    hls::when(take, [&] { next_queue[0] = q[1]; });
    const auto after_take = hls::name(hls::wrap<hls::uint<2>>(queued - take), "after_take");
    hls::when(fetched, [&] {
      hls::when(after_take == 0_c, [&] { next_queue[0] = arriving; }).otherwise([&] { next_queue[1] = arriving; });
    });
    queue.next = next_queue;
    queued.next = hls::wrap<hls::uint<2>>(after_take + fetched);

    // Shading pipeline: pixels of the staged group; the texel arrives with it.
    const auto& in = static_cast<const shade_input<C, D>&>(stage_in);
    const auto texel = hls::name(texel_from_word<C>(texture_rdata, in.texel_byte), "texel");
    auto shaded = shading.run(staged, 1_c, [&](auto& p) {
      shaded_group<C, D> s;
      s.y = in.y;
      s.group = in.group;
      s.mask = in.mask;
      std::array<counts<C, D>, L> px;
      for (int l = 0; l < L; ++l) {
        const hls::scope lane{"lane", l};
        px[l] = hls::name(shade<C>(in.values[l], texel, in.textured, in.heat, consts, [] {}), "shaded");
      }
      p.stage();
      for (int l = 0; l < L; ++l) s.pixel[l] = hls::select(in.background, consts.sky, px[l]);
      hls::name_fields(s);
      p.stage();
      // The shading unit, a copy a lane, each cut at its own stages.
      frame_group<C, D> f;
      f.y = s.y;
      f.group = s.group;
      f.mask = s.mask;
      p.lanes(L, [&](int l, auto& lane) {
        const hls::scope scope{"lane", l};
        f.pixels[l] = shader::pixel_of(s.pixel[l], [&] { lane.stage(); });
      });
      return f;
    });
    const auto& sg = shaded.data;
    using P = typename C::pixel_format;
    constexpr int per_word = P::pixels_per_word;
    std::array<bank_request<D>, frame_banks<C>> writes;
    const auto word = hls::name(hls::wrap<hls::uint<bank_address_bits>>(hls::uint<bank_address_bits, D>(sg.y) * hls::constant<groups>{} + sg.group), "frame_word");
    hls::uint<C::lane_bits, D> covered = 0_c;
    for (int b = 0; b < frame_banks<C>; ++b) {
      writes[b].addr = word;
      word_pixels<P, D> word_px;
      std::array<bit, per_word> word_covered;
      for (int k = 0; k < per_word; ++k) {
        word_px[k] = sg.pixels[per_word * b + k];
        word_covered[k] = sg.mask[per_word * b + k];
      }
      writes[b].wdata = pack_word<P>(word_px);
      writes[b].byte_enable = byte_enables<P>(word_covered);
      writes[b].write = shaded.valid & (sg.mask[2 * b] | sg.mask[2 * b + 1]);
      covered = hls::wrap<hls::uint<C::lane_bits>>(covered + sg.mask[2 * b] + sg.mask[2 * b + 1]);
    }
    frame = writes;
    hls::when(shaded.valid, [&] { pixel_count.next = hls::wrap<hls::uint<32>>(pixel_count + covered); });
    hls::when(staged & in.textured, [&] { textured_count.next = hls::wrap<hls::uint<32>>(textured_count + 1_c); });
    pixels = pixel_count;
    textured_pixels = textured_count;
    idle = !spans.valid & !fetched & (queued == 0_c) & !active & !staged & !shading.occupied();
  }
};

}  // namespace tailor::raster
