// The serial fill unit: the fill for small FPGAs (the iCE40 UP5K of the iCEBreaker), one
// pixel at a time through one shared 34x26-bit multiplier, reading its spans, triangles and
// textures from a 16-bit memory that the host writes (the command buffer, docs/board.md).
//
// Every product of the fill's arithmetic goes through the one multiplier, a product every
// two cycles (operands registered, then the product): plane_value() and shade() run once
// per product with products_in_turn, and once more for the result. They are the functions
// the C-sim and the 6-lane fill call, so the pixels are theirs bit for bit. A plane is
// evaluated at the span's first pixel (a + dx x0 + dy y: the same integer, modulo 2^52, as
// the group-and-lane stepping of the other views) and stepped by dx a pixel.
//
// Command buffer (16-bit words; a 32-bit packed word is two words, low half first):
//   0       span count          1   record base (word address)
//   2..5    frame constants, packed (sky, atmosphere, tau_far, tau_slope)   6..7  zero
//   8 + 2i  span i, packed serial_span: x0, x1, y, triangle (the background id: sky)
//   record base + 60 t: triangle t's seven planes (eight words each), then its shading
//           extras (four words: textured, texture size and base, heat)
//   textures anywhere: a record's tex_base is the 32-bit word address (word address / 2).
#pragma once

#include <array>
#include <string>

#include "raster/packing.hpp"
#include "raster/products_in_turn.hpp"
#include "raster/shade.hpp"

namespace tailor::raster {

using namespace hls::literals;

template <class C, class D>
struct serial_span {
  pixel_x<C, D> x0, x1;  // inclusive
  line_y<C, D> y;
  triangle_id<C, D> tri;
  HLS_FIELDS(x0, x1, y, tri)
};

// What the fill needs of a shading record besides its planes.
template <class C, class D>
struct shading_extras {
  hls::uint<1, D> textured;
  hls::uint<4, D> tex_log2_width, tex_log2_height;
  hls::uint<20, D> tex_base;
  hls::uint<14, D> heat;
  HLS_FIELDS(textured, tex_log2_width, tex_log2_height, tex_base, heat)
};

// The command buffer's layout, in 16-bit words.
template <class C>
struct serial_fill_layout {
  using V = hls::value_domain;
  static constexpr int memory_words = 1 << 14;
  static constexpr int header_words = 8;
  static constexpr int constants_words = 2 * packed_words<frame_constants<C, V>>;
  static constexpr int span_words = 2 * packed_words<serial_span<C, V>>;
  static constexpr int plane_words = 2 * packed_words<plane_eq<C, V>>;
  static constexpr int extras_words = 2 * packed_words<shading_extras<C, V>>;
  static constexpr int record_words = attribute_count * plane_words + extras_words;
  static constexpr int first_span = header_words;
  static_assert(constants_words == 4 && span_words == 2 && plane_words == 8 && extras_words == 4,
                "serial fill: the command buffer's fields are laid out for these sizes");
  static_assert(record_words == 60, "serial fill: a record's address is base + 64 t - 4 t");
};

// Cycles the unit spends, as its timing() states them.
struct serial_fill_timing {
  static constexpr int multiply_cycles = 2;  // operands registered, then the product
  static constexpr int pixel_products = 7;   // shade(): surface, heat (four), depth cue (two)
  static constexpr int plane_products = 2;
  static constexpr int pixel_cycles = multiply_cycles * pixel_products + 1;
  static constexpr int texel_cycles = 4;  // request, read, data, latch
};

template <class C, class D>
struct serial_fill : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using L = serial_fill_layout<C>;
  using T = serial_fill_timing;
  using V = hls::value_domain;
  static constexpr int products_count = T::pixel_products;
  using mul_schedule = products_in_turn<34, 26, products_count, D>;
  using product = typename mul_schedule::product;
  using address = uint<14>;

  // Phases.
  static constexpr auto p_idle = 0_c, p_header = 1_c, p_span = 2_c, p_plane = 3_c, p_evaluate = 4_c, p_extras = 5_c,
                        p_texel = 6_c, p_pixel = 7_c, p_background = 8_c;

  hls::in<bit> start{this, "start"};
  hls::out<address> mem_addr{this, "mem_addr"};
  hls::out<bit> mem_read{this, "mem_read"};
  hls::in<uint<16>> mem_rdata{this, "mem_rdata"};
  hls::out<bit> frame_write{this, "frame_write"};
  hls::out<address> frame_addr{this, "frame_addr"};
  hls::out<uint<16>> frame_data{this, "frame_data"};
  hls::out<bit> busy{this, "busy"};
  hls::out<bit> done{this, "done"};
  hls::out<uint<32>> pixels{this, "pixels"};

  hls::reg<uint<4>> phase{this, "phase", p_idle};
  // Memory reads: a burst of `read_left` words from `read_addr`; each arrives the cycle
  // after its read and shifts into the top of `window`.
  hls::reg<address> read_addr{this, "read_addr", 0_c};
  hls::reg<uint<4>> read_left{this, "read_left", 0_c};
  hls::reg<bit> arriving{this, "arriving", 0_c};
  hls::reg<uint<4>> arrived{this, "arrived", 0_c};
  hls::reg<uint<128>> window{this, "window", 0_c};
  // The frame's header and the span list.
  hls::reg<address> spans_left{this, "spans_left", 0_c};
  hls::reg<address> span_addr{this, "span_addr", 0_c};
  hls::reg<address> record_base{this, "record_base", 0_c};
  hls::reg<frame_constants<C, D>> constants{this, "constants"};
  // The span being filled and its triangle.
  hls::reg<pixel_x<C, D>> x{this, "x", 0_c};
  hls::reg<pixel_x<C, D>> x1{this, "x1", 0_c};
  hls::reg<line_y<C, D>> y{this, "y", 0_c};
  hls::reg<uint<3>> attribute{this, "attribute", 0_c};
  hls::reg<attribute_values<C, D>> values{this, "values"};
  hls::reg<std::array<sint<formats<C>::gradient>, attribute_count>> dx{this, "dx"};
  hls::reg<shading_extras<C, D>> extras{this, "extras"};
  hls::reg<uint<8>> texel{this, "texel", 0_c};
  // The shared multiplier and the products of the function in progress.
  hls::reg<uint<5>> cycle{this, "cycle", 0_c};
  hls::reg<typename mul_schedule::operand_a> op_a{this, "op_a", 0_c};
  hls::reg<typename mul_schedule::operand_b> op_b{this, "op_b", 0_c};
  hls::reg<std::array<product, products_count>> products{this, "products"};
  // Outputs, registered.
  hls::reg<bit> write_go{this, "write_go", 0_c};
  hls::reg<address> write_addr{this, "write_addr", 0_c};
  hls::reg<uint<16>> write_data{this, "write_data", 0_c};
  hls::reg<bit> finished{this, "finished", 0_c};
  hls::reg<uint<32>> pixel_count{this, "pixel_count", 0_c};

  std::string module_name() const override { return std::string("serial_fill_") + C::name; }
  std::string purpose() const override {
    return "serial span fill: one pixel at a time through one shared 34x26 multiplier, from a 16-bit command buffer";
  }
  std::string timing() const override {
    return "a triangle's pixel every " + std::to_string(T::pixel_cycles) + " cycles (" +
           std::to_string(T::pixel_cycles + T::texel_cycles) + " textured), a background pixel a cycle; a span "
           "costs 3 cycles to read and a triangle's span " + std::to_string(L::record_words + 1 + attribute_count * 5) +
           " more for its record and planes; mem_rdata is the word read the cycle before";
  }

  void tick() override {
    const auto& win = static_cast<const uint<128>&>(window);
    const auto& consts = static_cast<const frame_constants<C, D>&>(constants);
    const auto& ex = static_cast<const shading_extras<C, D>&>(extras);
    const auto& v = static_cast<const attribute_values<C, D>&>(values);
    const auto& prods = static_cast<const std::array<product, products_count>&>(products);

    // ---- memory bursts ----
    const bit reading = read_left != 0_c;
    mem_addr = read_addr;
    mem_read = reading;
    arriving.next = reading;
    hls::when(reading, [&] {
      read_addr.next = hls::wrap<address>(read_addr + 1_c);
      read_left.next = hls::wrap<uint<4>>(read_left - 1_c);
    });
    hls::when(arriving, [&] {
      window.next = hls::cat(mem_rdata, hls::bits<127, 16>(win));
      arrived.next = hls::wrap<uint<4>>(arrived + 1_c);
    });
    auto request = [&](const address& from, int words) {
      read_addr.next = from;
      read_left.next = uint<4>(words);
      arrived.next = 0_c;
    };
    auto goto_phase = [&](const auto& p) {
      phase.next = p;
      cycle.next = 0_c;
    };
    cycle.next = hls::wrap<uint<5>>(cycle + 1_c);

    // The next span, or the end of the list.
    auto next_span = [&] {
      hls::when(spans_left == 0_c, [&] {
        goto_phase(p_idle);
        finished.next = 1_c;
      }).otherwise([&] {
        request(span_addr, L::span_words);
        span_addr.next = hls::wrap<address>(span_addr + hls::constant<L::span_words>{});
        spans_left.next = hls::wrap<address>(spans_left - 1_c);
        goto_phase(p_span);
      });
    };

    // ---- the datapath functions, through the shared multiplier ----
    const auto plane = unpack<plane_eq<C, D>>(std::array<uint<32>, 4>{hls::bits<31, 0>(win), hls::bits<63, 32>(win),
                                                                       hls::bits<95, 64>(win), hls::bits<127, 96>(win)});
    const auto& tex = static_cast<const uint<8>&>(texel);
    auto plane_at = [&](auto& mul) { return plane_value<C>(plane, x, y, mul); };
    auto pixel_at = [&](auto& mul) { return shade<C>(v, tex, ex.textured, ex.heat, consts, [] {}, mul); };
    typename mul_schedule::operand_a a{};
    typename mul_schedule::operand_b b{};
    auto run_steps = [&](auto which, int count, auto&& function) {
      for (int k = 0; k < count; ++k) {
        hls::when((phase == which) & (cycle == uint<5>(T::multiply_cycles * k)), [&] {
          mul_schedule m(k, prods, a, b);
          function(m);
        });
      }
    };
    run_steps(p_evaluate, T::plane_products, plane_at);
    run_steps(p_pixel, T::pixel_products, pixel_at);
    op_a.next = a;
    op_b.next = b;
    auto next_products = prods;
    for (int k = 0; k < products_count; ++k) {
      hls::when(((phase == p_evaluate) | (phase == p_pixel)) & (cycle == uint<5>(T::multiply_cycles * k + 1)),
                [&] { next_products[static_cast<std::size_t>(k)] = op_a * op_b; });
    }
    products.next = next_products;
    auto result_of = [&](int count, auto&& function) {
      mul_schedule m(count, prods, a, b);
      const auto r = function(m);
      if (m.calls() != count) throw std::logic_error("serial_fill: the function's product count changed");
      return r;
    };
    const auto plane_result = result_of(T::plane_products, plane_at);
    const auto pixel_result = result_of(T::pixel_products, pixel_at);
    const bit plane_done = (phase == p_evaluate) & (cycle == hls::constant<T::multiply_cycles * T::plane_products>{});
    const bit pixel_done = (phase == p_pixel) & (cycle == hls::constant<T::multiply_cycles * T::pixel_products>{});

    // Values: a plane's value at the span's first pixel, or a step of dx after a pixel.
    auto next_values = v;
    auto next_dx = static_cast<const std::array<sint<formats<C>::gradient>, attribute_count>&>(dx);
    for (int j = 0; j < attribute_count; ++j) {
      hls::when(plane_done & (attribute == uint<3>(j)), [&] {
        next_values[static_cast<std::size_t>(j)] = plane_result;
        next_dx[static_cast<std::size_t>(j)] = plane.dx;
      });
    }
    std::array<plane_eq<C, D>, attribute_count> steps;
    for (int j = 0; j < attribute_count; ++j) steps[static_cast<std::size_t>(j)].dx = next_dx[static_cast<std::size_t>(j)];
    hls::when(pixel_done, [&] { next_values = values_step<C>(v, steps, 1); });
    values.next = next_values;
    dx.next = next_dx;

    // The texel under the pixel: its 16-bit word (the 32-bit word's half), then its byte.
    const auto at = texel_of<C>(v, ex.tex_log2_width, ex.tex_log2_height, ex.tex_base);
    const auto texel_word = hls::wrap<address>(hls::cat(at.word, hls::bit<1>(at.byte)));
    const auto top = hls::bits<127, 112>(win);

    // ---- phases ----
    write_go.next = 0_c;
    finished.next = 0_c;
    auto write_pixel = [&](const uint<C::pixel_bits>& p) {
      write_go.next = 1_c;
      write_addr.next = hls::cat(y, x);
      write_data.next = p;
      pixel_count.next = hls::wrap<uint<32>>(pixel_count + 1_c);
    };
    auto next_pixel_or_span = [&] {
      hls::when(x == x1, next_span).otherwise([&] {
        x.next = hls::wrap<pixel_x<C, V>>(x + 1_c);
        goto_phase(hls::select(ex.textured, uint<4>(p_texel), uint<4>(p_pixel)));
      });
    };
    hls::when(phase == p_idle, [&] {
      hls::when(start, [&] {
        request(address(0_c), L::header_words);
        goto_phase(p_header);
      });
    }).elsewhen(phase == p_header, [&] {
      hls::when(arrived == hls::constant<L::header_words>{}, [&] {
        spans_left.next = hls::wrap<address>(hls::bits<15, 0>(win));
        record_base.next = hls::wrap<address>(hls::bits<31, 16>(win));
        constants.next = unpack<frame_constants<C, D>>(std::array<uint<32>, 2>{hls::bits<63, 32>(win), hls::bits<95, 64>(win)});
        span_addr.next = address(L::first_span);
        // next_span() on the registers as they will be: the count is known only now.
        hls::when(hls::bits<15, 0>(win) == 0_c, [&] {
          goto_phase(p_idle);
          finished.next = 1_c;
        }).otherwise([&] {
          request(address(L::first_span), L::span_words);
          span_addr.next = address(L::first_span + L::span_words);
          spans_left.next = hls::wrap<address>(hls::bits<15, 0>(win) - 1_c);
          goto_phase(p_span);
        });
      });
    }).elsewhen(phase == p_span, [&] {
      hls::when(arrived == hls::constant<L::span_words>{}, [&] {
        const auto s = unpack<serial_span<C, D>>(std::array<uint<32>, 1>{hls::bits<127, 96>(win)});
        x.next = s.x0;
        x1.next = s.x1;
        y.next = s.y;
        hls::when(s.tri == hls::constant<background_id<C>>{}, [&] { goto_phase(p_background); }).otherwise([&] {
          const uint<16> t = s.tri;
          request(hls::wrap<address>(record_base + (t << 6) - (t << 2)), L::plane_words);
          attribute.next = 0_c;
          goto_phase(p_plane);
        });
      });
    }).elsewhen(phase == p_plane, [&] {
      hls::when(arrived == hls::constant<L::plane_words>{}, [&] { goto_phase(p_evaluate); });
    }).elsewhen(phase == p_evaluate, [&] {
      hls::when(plane_done, [&] {
        attribute.next = hls::wrap<uint<3>>(attribute + 1_c);
        // The next burst continues where this one ended.
        hls::when(attribute == hls::constant<attribute_count - 1>{}, [&] {
          request(read_addr, L::extras_words);
          goto_phase(p_extras);
        }).otherwise([&] {
          request(read_addr, L::plane_words);
          goto_phase(p_plane);
        });
      });
    }).elsewhen(phase == p_extras, [&] {
      hls::when(arrived == hls::constant<L::extras_words>{}, [&] {
        const auto e = unpack<shading_extras<C, D>>(std::array<uint<32>, 2>{hls::bits<95, 64>(win), hls::bits<127, 96>(win)});
        extras.next = e;
        goto_phase(hls::select(e.textured, uint<4>(p_texel), uint<4>(p_pixel)));
      });
    }).elsewhen(phase == p_texel, [&] {
      hls::when(cycle == 0_c, [&] { request(texel_word, 1); });
      hls::when((cycle != 0_c) & (arrived == 1_c), [&] {
        texel.next = texel_from_word<C>(hls::cat(top, top), at.byte);
        goto_phase(p_pixel);
      });
    }).elsewhen(phase == p_pixel, [&] {
      hls::when(pixel_done, [&] {
        write_pixel(pixel_result);
        next_pixel_or_span();
      });
    }).elsewhen(phase == p_background, [&] {
      write_pixel(consts.sky);
      hls::when(x == x1, next_span).otherwise([&] { x.next = hls::wrap<pixel_x<C, V>>(x + 1_c); });
    });

    frame_write = write_go;
    frame_addr = write_addr;
    frame_data = write_data;
    busy = phase != p_idle;
    done = finished;
    pixels = pixel_count;
  }
};

}  // namespace tailor::raster
