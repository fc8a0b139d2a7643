// The serial fill unit: the fill for small FPGAs (the iCE40 UP5K of the iCEBreaker), one
// pixel at a time through one shared 34x16-bit multiplier, reading its spans, triangles and
// textures from a 16-bit memory that the host writes (the command buffer, docs/board.md).
//
// Every product of the fill's arithmetic goes through the one multiplier, a product every
// four cycles (its operands, the DSPs' input registers, their product registers, then the
// digits' sum into the operation's register: hls/digit_multiplier.hpp, so that every DSP
// path is timed against the clock), and the values the functions keep
// (mul.keep) are registered in a cycle each, which cuts their long paths: plane_value() and
// shade() run once per operation with products_in_turn, and once more for the result. They
// are the functions the C-sim and the 6-lane fill call, so the pixels are theirs bit for
// bit. Values and gradients rotate through one adder (a step of all seven after each
// pixel), which saves six 52-bit adders and their multiplexers. A plane is
// evaluated at the span's first pixel (a + dx x0 + dy y: the same integer, modulo 2^52, as
// the group-and-lane stepping of the other views) and stepped by dx a pixel.
//
// Command buffer (16-bit words; a 32-bit packed word is two words, low half first):
//   0       span count          1   record base (word address)
//   2..5    frame constants, packed (sky, atmosphere, tau_far, tau_slope)   6..7  zero
//   8 + 2i  span i, packed serial_span: x0, x1, y, triangle (the background id: sky)
//   record base + 60 t: triangle t's seven planes (eight words each), then its
//           triangle_shading (four words: textured, texture size and base, heat)
//   textures anywhere: a record's tex_base is the 32-bit word address (word address / 2).
#pragma once

#include <algorithm>
#include <array>
#include <string>

#include "hls/digit_multiplier.hpp"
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

// The command buffer's layout, in 16-bit words.
template <class C>
struct serial_fill_layout {
  using V = hls::value_domain;
  static constexpr int memory_words = 1 << 14;  // the board's command buffer (docs/board.md)
  static constexpr int header_words = 8;
  static constexpr int constants_words = 2 * packed_words<frame_constants<C, V>>;
  static constexpr int span_words = 2 * packed_words<serial_span<C, V>>;
  static constexpr int plane_words = 2 * packed_words<plane_eq<C, V>>;
  static constexpr int extras_words = 2 * packed_words<triangle_shading<C, V>>;
  static constexpr int record_words = attribute_count * plane_words + extras_words;
  static constexpr int first_span = header_words;
  static_assert(constants_words == 4 && span_words == 2 && plane_words == 8 && extras_words == 4,
                "serial fill: the command buffer's fields are laid out for these sizes");
  static_assert(record_words == 60, "serial fill: a record's address is base + 64 t - 4 t");
};

// Cycles the unit spends, as its timing() states them.
struct serial_fill_timing {
  static constexpr int product_cycles = 4;    // operands, digits into the DSPs, their product, the sum registered
  static constexpr int kept_cycles = 1;       // the value registered
  // shade(): seven products and five kept values; tau_slope * q (24 x 24 bits) is two passes
  // of the 34x16 multiplier and their sum kept.
  static constexpr int pixel_products = 8, pixel_kept = 6;
  static constexpr int plane_products = 2, plane_kept = 1;  // plane_value()
  static constexpr int pixel_operations = pixel_products + pixel_kept;
  static constexpr int plane_operations = plane_products + plane_kept;
  static constexpr int pixel_compute = product_cycles * pixel_products + kept_cycles * pixel_kept;  // then the result
  static constexpr int plane_compute = product_cycles * plane_products + kept_cycles * plane_kept;
  static constexpr int pixel_cycles = pixel_compute + 1 + attribute_count;  // then a step of each attribute
  static constexpr int texel_cycles = 5;  // address, request, read, data, latch
  // Measured by tests/raster/serial_fill_test.cpp: the header (and the end), each span's
  // read, and for a triangle's span its record and seven planes before the first pixel.
  static constexpr int list_cycles = 11;
  static constexpr int span_cycles = 4;
  static constexpr int record_cycles = 146;
};

template <class C, class D>
struct serial_fill : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using L = serial_fill_layout<C>;
  using T = serial_fill_timing;
  using V = hls::value_domain;
  static constexpr int registers_count = T::pixel_operations;
  static constexpr int multiplier_a = 34, multiplier_b = 16;
  using mul_schedule = products_in_turn<multiplier_a, multiplier_b, 60, registers_count, D>;
  using product = typename mul_schedule::word;
  // One address width for the command buffer and the frame: both are 2^14 16-bit words.
  using address = uint<hls::clog2(L::memory_words)>;
  static_assert(C::width * C::height <= L::memory_words, "serial fill: the frame must fit the 16K-word frame buffer");
  static_assert(is_grey_counts<typename C::shader>,
                "serial fill: it writes grey counts, which the board's sensor stage and video read; a shading unit "
                "of a configuration's own runs in the 6-lane fill only");

  // Phases.
  HLS_STATES(fill_phase, idle, header, span, plane, evaluate, extras, texel, pixel, background, step);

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

  hls::reg<uint<4>> phase{this, "phase", fill_phase::idle};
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
  hls::reg<std::array<attribute_gradient<C, D>, attribute_count>> dx{this, "dx"};
  hls::reg<triangle_shading<C, D>> extras{this, "extras"};  // of the span's triangle
  hls::reg<uint<8>> texel{this, "texel", 0_c};
  hls::reg<address> texel_addr{this, "texel_addr", 0_c};
  // The shared multiplier and the products of the function in progress.
  using step_count = uint<hls::clog2(std::max(T::pixel_compute, T::plane_compute) + 1)>;
  hls::reg<step_count> cycle{this, "cycle", 0_c};
  hls::instance<hls::digit_multiplier<multiplier_a, multiplier_b, D>> multiplier{this, "multiplier"};
  hls::reg<std::array<product, registers_count>> products{this, "products"};
  // Outputs, registered.
  hls::reg<bit> write_go{this, "write_go", 0_c};
  hls::reg<address> write_addr{this, "write_addr", 0_c};
  hls::reg<uint<16>> write_data{this, "write_data", 0_c};
  hls::reg<bit> finished{this, "finished", 0_c};
  hls::reg<uint<32>> pixel_count{this, "pixel_count", 0_c};

  std::string module_name() const override { return std::string("serial_fill_") + C::name; }
  std::string source_header() const override { return "raster/serial_fill_unit.hpp"; }
  std::string purpose() const override {
    return "serial span fill: one pixel at a time through one shared 34x16 multiplier, from a 16-bit command buffer";
  }
  std::string timing() const override {
    return "a triangle's pixel every " + std::to_string(T::pixel_cycles) + " cycles (" +
           std::to_string(T::pixel_cycles + T::texel_cycles) + " textured; the last of a span " +
           std::to_string(attribute_count) + " fewer), a background pixel a cycle; a span costs " +
           std::to_string(T::span_cycles) + " cycles to read and a triangle's span " + std::to_string(T::record_cycles) +
           " more for its record and planes; a list " + std::to_string(T::list_cycles) +
           "; mem_rdata is the word read the cycle before";
  }

 protected:
  void behaviour() override {
    const auto& win = static_cast<const uint<128>&>(window);
    const auto& consts = static_cast<const frame_constants<C, D>&>(constants);
    const auto& ex = static_cast<const triangle_shading<C, D>&>(extras);
    const auto& v = static_cast<const attribute_values<C, D>&>(values);
    const auto& prods = static_cast<const std::array<product, registers_count>&>(products);

    // ---- memory bursts ----
    const bit reading = hls::name(read_left != 0_c, "reading");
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
    cycle.next = hls::wrap<step_count>(cycle + 1_c);

    // The next span, or the end of the list.
    auto next_span = [&] {
      hls::when(spans_left == 0_c, [&] {
        goto_phase(fill_phase::idle);
        finished.next = 1_c;
      }).otherwise([&] {
        request(span_addr, L::span_words);
        span_addr.next = hls::wrap<address>(span_addr + hls::constant<L::span_words>{});
        spans_left.next = hls::wrap<address>(spans_left - 1_c);
        goto_phase(fill_phase::span);
      });
    };

    // ---- the datapath functions, through the shared multiplier ----
    // Its product comes from its registers; its operands, set below, are this cycle's.
    multiplier.tick();
    const auto plane = unpack<plane_eq<C, D>>(std::array<uint<32>, 4>{hls::bits<31, 0>(win), hls::bits<63, 32>(win),
                                                                       hls::bits<95, 64>(win), hls::bits<127, 96>(win)});
    const auto& tex = static_cast<const uint<8>&>(texel);
    auto plane_at = [&](auto& mul) { return plane_value<C>(plane, x, y, mul); };
    auto pixel_at = [&](auto& mul) { return shade<C>(v, tex, ex.textured, ex.heat, consts, [] {}, mul); };
    typename mul_schedule::operand_a a{};
    typename mul_schedule::operand_b b{};
    auto next_products = prods;
    // The result first: it tells which operations are products.
    auto result_of = [&](int products_made, int values_kept, auto&& function) {
      mul_schedule m(products_made + values_kept, prods, next_products, a, b);
      const auto r = function(m);
      const auto& ops = m.operations();
      if (std::count(ops.begin(), ops.end(), mul_schedule::operation::product) != products_made ||
          m.calls() != products_made + values_kept) {
        throw std::logic_error("serial_fill: the function's operations are not those serial_fill_timing counts");
      }
      return std::make_pair(r, ops);
    };
    const auto [plane_result, plane_operations] = result_of(T::plane_products, T::plane_kept, plane_at);
    const auto [pixel_result, pixel_operations] = result_of(T::pixel_products, T::pixel_kept, pixel_at);
    // A product: its operands go to the multiplier in its first cycle, and its last
    // registers the multiplier's product; a kept value: registered in its one cycle. The
    // steps are exclusive, so the operands are an AND-OR of each step's (a tree, not a chain
    // of multiplexers in front of the multiplier).
    auto run_steps = [&](auto which, const auto& operations, auto&& function) {
      int at = 0;  // the cycle operation k starts at
      for (std::size_t k = 0; k < operations.size(); ++k) {
        const bool is_product = operations[k] == mul_schedule::operation::product;
        const bit now = hls::name((phase == which) & (cycle == step_count(at)), which, "_step_", static_cast<int>(k));
        // Step k's operands are 0 unless it is this step's cycle (so the cycle model runs
        // only the current step); ORed into the multiplier's.
        typename mul_schedule::operand_a ak{};
        typename mul_schedule::operand_b bk{};
        hls::when(now, [&] {
          mul_schedule m(static_cast<int>(k), prods, next_products, ak, bk);
          function(m);
        });
        if (is_product) {
          a = a | ak;
          b = b | bk;
          hls::when((phase == which) & (cycle == step_count(at + T::product_cycles - 1)),
                    [&] { next_products[k] = multiplier->product; });
        }
        at += is_product ? T::product_cycles : T::kept_cycles;
      }
    };
    run_steps(fill_phase::evaluate, plane_operations, plane_at);
    run_steps(fill_phase::pixel, pixel_operations, pixel_at);
    multiplier->a = a;
    multiplier->b = b;
    products.next = next_products;
    const bit plane_done = hls::name((phase == fill_phase::evaluate) & (cycle == hls::constant<T::plane_compute>{}), "plane_done");
    const bit pixel_done = hls::name((phase == fill_phase::pixel) & (cycle == hls::constant<T::pixel_compute>{}), "pixel_done");

    // Values and gradients rotate through one adder: a plane's value at the span's first
    // pixel enters at the end (seven planes bring attribute 0 back to slot 0), and after a
    // pixel seven rotations step each attribute by dx in turn.
    const auto& g = static_cast<const std::array<attribute_gradient<C, D>, attribute_count>&>(dx);
    const bit stepping = phase == fill_phase::step;
    hls::when(plane_done | stepping, [&] {
      auto rotated_values = v;
      auto rotated_dx = g;
      for (std::size_t j = 0; j + 1 < attribute_count; ++j) {
        rotated_values[j] = v[j + 1];
        rotated_dx[j] = g[j + 1];
      }
      rotated_values[attribute_count - 1] = hls::select(plane_done, plane_result, value_step<C>(v[0], g[0], 1));
      rotated_dx[attribute_count - 1] = hls::select(plane_done, plane.dx, g[0]);
      values.next = rotated_values;
      dx.next = rotated_dx;
    });

    // The texel under the pixel: its 16-bit word (the 32-bit word's half), then its byte.
    const auto at = hls::name(texel_of<C>(v, ex.tex_log2_width, ex.tex_log2_height, ex.tex_base), "texel_at");
    const auto texel_word = hls::name(hls::wrap<address>(hls::cat(at.word, hls::bit<1>(at.byte))), "texel_word");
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
    auto next_pixel = [&] {
      x.next = hls::wrap<pixel_x<C, V>>(x + 1_c);
      goto_phase(hls::select(ex.textured, uint<4>(fill_phase::texel), uint<4>(fill_phase::pixel)));
    };
    hls::when(phase == fill_phase::idle, [&] {
      hls::when(start, [&] {
        request(address(0_c), L::header_words);
        goto_phase(fill_phase::header);
      });
    }).elsewhen(phase == fill_phase::header, [&] {
      hls::when(arrived == hls::constant<L::header_words>{}, [&] {
        spans_left.next = hls::wrap<address>(hls::bits<15, 0>(win));
        record_base.next = hls::wrap<address>(hls::bits<31, 16>(win));
        constants.next = unpack<frame_constants<C, D>>(std::array<uint<32>, 2>{hls::bits<63, 32>(win), hls::bits<95, 64>(win)});
        span_addr.next = address(L::first_span);
        // next_span() on the registers as they will be: the count is known only now.
        hls::when(hls::bits<15, 0>(win) == 0_c, [&] {
          goto_phase(fill_phase::idle);
          finished.next = 1_c;
        }).otherwise([&] {
          request(address(L::first_span), L::span_words);
          span_addr.next = address(L::first_span + L::span_words);
          spans_left.next = hls::wrap<address>(hls::bits<15, 0>(win) - 1_c);
          goto_phase(fill_phase::span);
        });
      });
    }).elsewhen(phase == fill_phase::span, [&] {
      hls::when(arrived == hls::constant<L::span_words>{}, [&] {
        const auto s = unpack<serial_span<C, D>>(std::array<uint<32>, 1>{hls::bits<127, 96>(win)});
        x.next = s.x0;
        x1.next = s.x1;
        y.next = s.y;
        hls::when(s.tri == hls::constant<background_id<C>>{}, [&] { goto_phase(fill_phase::background); }).otherwise([&] {
          const uint<16> t = s.tri;
          request(hls::wrap<address>(record_base + (t << 6) - (t << 2)), L::plane_words);
          attribute.next = 0_c;
          goto_phase(fill_phase::plane);
        });
      });
    }).elsewhen(phase == fill_phase::plane, [&] {
      hls::when(arrived == hls::constant<L::plane_words>{}, [&] { goto_phase(fill_phase::evaluate); });
    }).elsewhen(phase == fill_phase::evaluate, [&] {
      hls::when(plane_done, [&] {
        attribute.next = hls::wrap<uint<3>>(attribute + 1_c);
        // The next burst continues where this one ended.
        hls::when(attribute == hls::constant<attribute_count - 1>{}, [&] {
          request(read_addr, L::extras_words);
          goto_phase(fill_phase::extras);
        }).otherwise([&] {
          request(read_addr, L::plane_words);
          goto_phase(fill_phase::plane);
        });
      });
    }).elsewhen(phase == fill_phase::extras, [&] {
      hls::when(arrived == hls::constant<L::extras_words>{}, [&] {
        const auto e = unpack<triangle_shading<C, D>>(std::array<uint<32>, 2>{hls::bits<95, 64>(win), hls::bits<127, 96>(win)});
        extras.next = e;
        goto_phase(hls::select(e.textured, uint<4>(fill_phase::texel), uint<4>(fill_phase::pixel)));
      });
    }).elsewhen(phase == fill_phase::texel, [&] {
      // The address is registered first: texel_of() is a long path on its own.
      hls::when(cycle == 0_c, [&] { texel_addr.next = texel_word; });
      hls::when(cycle == 1_c, [&] { request(texel_addr, 1); });
      hls::when((cycle > 1_c) & (arrived == 1_c), [&] {
        texel.next = texel_from_word<C>(hls::cat(top, top), at.byte);
        goto_phase(fill_phase::pixel);
      });
    }).elsewhen(phase == fill_phase::pixel, [&] {
      hls::when(pixel_done, [&] {
        write_pixel(pixel_result);
        hls::when(x == x1, next_span).otherwise([&] { goto_phase(fill_phase::step); });
      });
    }).elsewhen(phase == fill_phase::step, [&] {
      hls::when(cycle == hls::constant<attribute_count - 1>{}, next_pixel);
    }).elsewhen(phase == fill_phase::background, [&] {
      write_pixel(consts.sky);
      hls::when(x == x1, next_span).otherwise([&] { x.next = hls::wrap<pixel_x<C, V>>(x + 1_c); });
    });

    frame_write = write_go;
    frame_addr = write_addr;
    frame_data = write_data;
    busy = phase != fill_phase::idle;
    done = finished;
    pixels = pixel_count;
  }
};

}  // namespace tailor::raster
