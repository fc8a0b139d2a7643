// The board core of the iCEBreaker build: a UART host link; the four SPRAMs as a command
// buffer, an upload buffer and two 128x128x16 frame buffers (double-buffered, swapped only
// at vertical blank); the serial fill (raster/serial_fill_unit.hpp) from the command buffer's
// spans and triangles into the upload buffer; the infrared sensor stage (raster/sensor.hpp,
// the C-sim's own datapath) from the upload buffer into the back buffer; and 640x480 video out
// that shows the front buffer scaled up to 480x480 (as InfiniteReality's display hardware
// resizes a smaller frame buffer).
//
// One clock, the pixel clock. The front buffer's SPRAM serves the video inside the 480x480
// window and link read-back in the cycles outside it, so the two never contend; the link
// writes the command and upload buffers only while the fill is idle (it takes no bytes while
// the fill runs), and only the sensor stage (or a copy) writes the back buffer. Link
// protocol: docs/board.md.
#pragma once

#include <array>
#include <string>

#include "board/link_protocol.hpp"
#include "board/uart_rx.hpp"
#include "board/video_mode.hpp"
#include "examples/uart_tx.hpp"
#include "raster/sensor.hpp"
#include "raster/serial_fill_unit.hpp"

namespace tailor::board {

using namespace hls::literals;

template <class D>
struct display_board : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  static constexpr int pixels = video_mode::frame_side * video_mode::frame_side;  // 16384: one SPRAM
  using pixel_addr = uint<14>;

  // Link states.
  static constexpr auto l_command = 0_c;
  static constexpr auto l_arguments = 1_c;
  static constexpr auto l_write = 2_c;
  static constexpr auto l_read = 3_c;
  static constexpr auto l_swap = 4_c;
  static constexpr auto l_reply = 5_c;
  static constexpr auto l_process = 6_c;
  static constexpr auto l_fill = 7_c;
  static constexpr int process_steps = link_command::sensor_cycles_per_pixel;

  explicit display_board(int cycles_per_bit = 25)
      : rx_unit(this, "rx_unit", cycles_per_bit), tx_unit(this, "tx_unit", cycles_per_bit), cycles_per_bit_(cycles_per_bit) {}

  hls::in<bit> rx{this, "rx"};
  hls::out<bit> tx{this, "tx"};
  hls::out<bit> dvi_de{this, "dvi_de"};
  hls::out<bit> dvi_hsync{this, "dvi_hsync"};
  hls::out<bit> dvi_vsync{this, "dvi_vsync"};
  hls::out<uint<4>> dvi_r{this, "dvi_r"};
  hls::out<uint<4>> dvi_g{this, "dvi_g"};
  hls::out<uint<4>> dvi_b{this, "dvi_b"};
  hls::out<bit> front_buffer{this, "front_buffer"};
  hls::out<uint<16>> frames_shown{this, "frames_shown"};
  hls::out<uint<16>> bad_commands{this, "bad_commands"};
  hls::out<uint<16>> dropped_pixels{this, "dropped_pixels"};
  hls::out<uint<16>> framing_errors{this, "framing_errors"};

  hls::instance<uart_rx<D>> rx_unit;
  hls::instance<examples::uart_tx<D>> tx_unit;
  std::array<hls::ram<uint<16>, pixels>, 2> buffer{{{this, "buffer0", hls::memory_kind::spram},
                                                    {this, "buffer1", hls::memory_kind::spram}}};
  hls::ram<uint<16>, pixels> upload{this, "upload", hls::memory_kind::spram};  // what 'W' or 'F' writes
  hls::ram<uint<16>, link_command::command_words> commands{this, "commands", hls::memory_kind::spram};
  hls::instance<raster::serial_fill<raster::ir_config, D>> fill_unit{this, "fill_unit"};

  // Video.
  hls::reg<uint<10>> h{this, "h", 0_c};
  hls::reg<uint<10>> v{this, "v", 0_c};
  hls::reg<uint<7>> column{this, "column", 0_c};  // source pixel under (h, v), with remainders
  hls::reg<uint<9>> column_rem{this, "column_rem", 0_c};
  hls::reg<uint<7>> row{this, "row", 0_c};
  hls::reg<uint<9>> row_rem{this, "row_rem", 0_c};
  hls::reg<bit> stepping_columns{this, "stepping_columns", 0_c};  // h in [80, 559): the column steps
  hls::reg<bit> window_columns{this, "window_columns", 0_c};      // h in [80, 560)
  hls::reg<bit> window_lines{this, "window_lines", 1_c};          // v in [0, 480)
  hls::reg<bit> read_stage{this, "read_stage", 0_c};  // the first stage: a source pixel was read
  hls::reg<bit> de_stage{this, "de_stage", 0_c};
  hls::reg<bit> hsync_stage{this, "hsync_stage", 1_c};
  hls::reg<bit> vsync_stage{this, "vsync_stage", 1_c};
  hls::reg<bit> de{this, "de", 0_c};
  hls::reg<bit> hsync_n{this, "hsync_n", 1_c};
  hls::reg<bit> vsync_n{this, "vsync_n", 1_c};
  hls::reg<uint<4>> grey{this, "grey", 0_c};
  hls::reg<bit> front{this, "front", 0_c};
  hls::reg<bit> swap_pending{this, "swap_pending", 0_c};
  hls::reg<uint<16>> shown{this, "shown", 0_c};

  // Link.
  hls::reg<uint<3>> link{this, "link", l_command};
  hls::reg<uint<8>> command{this, "command", 0_c};
  hls::reg<uint<3>> argument_index{this, "argument_index", 0_c};
  hls::reg<uint<48>> arguments{this, "arguments", 0_c};  // the bytes before the last, newest on top
  hls::reg<uint<16>> address{this, "address", 0_c};
  hls::reg<uint<16>> remaining{this, "remaining", 0_c};
  hls::reg<bit> high_byte{this, "high_byte", 0_c};
  hls::reg<uint<8>> low_byte{this, "low_byte", 0_c};
  hls::reg<bit> write_go{this, "write_go", 0_c};          // a word from the link, this cycle
  hls::reg<bit> write_commands{this, "write_commands", 0_c};  // ... for the command buffer
  hls::reg<bit> write_target{this, "write_target", 0_c};      // the buffer a 'W' started in
  hls::reg<bit> fill_go{this, "fill_go", 0_c};             // starts the fill
  hls::reg<pixel_addr> write_address{this, "write_address", 0_c};
  hls::reg<uint<16>> write_pixel{this, "write_pixel", 0_c};
  hls::reg<bit> read_go{this, "read_go", 0_c};            // a read-back at the next free cycle
  hls::reg<bit> read_pending{this, "read_pending", 0_c};  // a read-back word arrives this cycle
  hls::reg<bit> read_from{this, "read_from", 0_c};        // the buffer it was read from
  hls::reg<bit> word_held{this, "word_held", 0_c};
  hls::reg<uint<16>> word{this, "word", 0_c};
  hls::reg<std::array<uint<8>, 8>> reply{this, "reply"};
  hls::reg<uint<3>> reply_last{this, "reply_last", 0_c};
  hls::reg<uint<3>> reply_index{this, "reply_index", 0_c};
  hls::reg<bit> tx_full{this, "tx_full", 0_c};
  hls::reg<uint<8>> tx_byte{this, "tx_byte", 0_c};
  hls::reg<uint<16>> bad{this, "bad", 0_c};
  // The sensor stage: pixel (px, py), neighbour step, the 3x3 window, its parameters.
  hls::reg<uint<7>> px{this, "px", 0_c};
  hls::reg<uint<7>> py{this, "py", 0_c};
  hls::reg<uint<4>> step{this, "step", 0_c};
  hls::reg<std::array<uint<14>, 9>> window{this, "window"};
  hls::reg<bit> finishing{this, "finishing", 0_c};  // the last pixel is in the sensor pipeline
  hls::pipeline<D> sensing{this, "sensing", 3};
  hls::reg<uint<32>> seed{this, "seed", 0_c};
  hls::reg<uint<16>> frame_number{this, "frame_number", 0_c};
  hls::reg<bit> sensor_on{this, "sensor_on", 0_c};
  hls::reg<bit> out_go{this, "out_go", 0_c};  // a processed pixel for the back buffer, this cycle
  hls::reg<pixel_addr> out_address{this, "out_address", 0_c};
  hls::reg<uint<16>> out_pixel{this, "out_pixel", 0_c};
  hls::reg<uint<16>> dropped{this, "dropped", 0_c};

  std::string module_name() const override { return "display_board_c" + std::to_string(cycles_per_bit_); }
  std::string purpose() const override {
    return "board core: UART host link, serial fill, sensor stage, double-buffered 128x128 SPRAM frame, 640x480 video "
           "scaled up";
  }
  std::string timing() const override {
    return "clk is the pixel clock; the video outputs are 2 cycles behind the raster counters; the link runs at clk / " +
           std::to_string(cycles_per_bit_) + " baud";
  }

 protected:
  void behaviour() override {
    using M = video_mode;
    rx_unit->rx = rx;
    rx_unit.tick();
    tx_unit.tick();
    fill_unit->start = fill_go;
    fill_unit->mem_rdata = commands.q();
    fill_unit.tick();
    const bit byte_in = rx_unit->byte_valid;
    const auto& byte = rx_unit->byte_data;

    // ---- video: a pixel a cycle, two stages (read the source pixel, then the outputs) ----
    const pixel_addr source = hls::cat(row, column);
    const auto& front_q = hls::select(front, buffer[1].q(), buffer[0].q());
    const bit video_reads = window_columns & window_lines;
    read_stage.next = video_reads;
    de_stage.next = (h < hls::constant<M::width>{}) & (v < hls::constant<M::height>{});
    hsync_stage.next = !((h >= hls::constant<M::h_sync_start>{}) & (h < hls::constant<M::h_sync_end>{}));
    vsync_stage.next = !((v >= hls::constant<M::v_sync_start>{}) & (v < hls::constant<M::v_sync_end>{}));
    de.next = de_stage;
    hsync_n.next = hsync_stage;
    vsync_n.next = vsync_stage;
    grey.next = hls::select(read_stage, hls::bits<13, 10>(front_q), hls::uint<4, D>(0_c));
    advance_video();

    // ---- link ----
    const pixel_addr address_low = hls::bits<13, 0>(address);
    const bit address_ok = hls::bits<15, 14>(address) == 0_c;  // < 16384, without a carry chain
    // A write stays in the buffer it started in (upload: below 0x4000, command: 0x4000 up).
    const bit write_ok = hls::bits<15, 14>(address) == hls::cat(uint<1>(0_c), write_target);
    const auto next_address = hls::wrap<uint<16>>(address + 1_c);
    const auto next_remaining = hls::wrap<uint<16>>(remaining - 1_c);
    // Bytes to the host go through a one-byte register, so the link's state logic does not
    // reach into the transmitter's reload logic in the same cycle.
    tx_unit->byte.valid = tx_full;
    tx_unit->byte.data = tx_byte;
    hls::when(tx_unit->byte.fire(), [&] { tx_full.next = 0_c; });
    const bit can_send = !tx_full;
    auto send = [&](const uint<8>& b) {
      tx_full.next = 1_c;
      tx_byte.next = b;
    };
    // SPRAM requests are registered first, so each enable and address is a function of
    // registers only (the SPRAMs sit far from the logic on the UP5K).
    write_go.next = 0_c;
    fill_go.next = 0_c;
    // The sensor stage's datapath, pipelined: the noise hash, then raster::sensor_pixel with
    // its own cut points. A pixel enters when its window is complete (every 11 cycles).
    const bit window_complete = (link == l_process) & (step == hls::constant<process_steps - 1>{});
    const auto& win = static_cast<const std::array<uint<14>, 9>&>(window);
    const auto sensed = sensing.run(window_complete, 1_c, [&](auto& p) {
      const auto h = raster::sensor_hash<D>(seed, frame_number, px, py);
      p.stage();
      const auto noisy = raster::sensor_pixel<raster::ir_config>(win, h, [&] { p.stage(); });
      return hls::select(sensor_on, noisy, win[4]);
    });
    out_go.next = sensed.valid;
    out_pixel.next = sensed.data;
    const bit read_now = read_go & !video_reads;  // read-back takes the cycles the video leaves
    hls::when(link == l_command, [&] {
      hls::when(byte_in, [&] {
        command.next = byte;
        hls::when((byte == hls::constant<link_command::write>{}) | (byte == hls::constant<link_command::read>{}) |
                      (byte == hls::constant<link_command::process>{}), [&] {
          link.next = l_arguments;
          argument_index.next = 0_c;
        }).elsewhen(byte == hls::constant<link_command::fill>{}, [&] {
          link.next = l_fill;
          fill_go.next = 1_c;
        }).elsewhen(byte == hls::constant<link_command::swap>{}, [&] {
          link.next = l_swap;
          swap_pending.next = 1_c;
        }).elsewhen(byte == hls::constant<link_command::status>{}, [&] {
          std::array<uint<8>, 8> r;
          const std::array<uint<16>, 4> fields{shown, bad, dropped, rx_unit->framing_errors};
          for (int k = 0; k < 4; ++k) {
            r[static_cast<std::size_t>(2 * k)] = hls::bits<7, 0>(fields[static_cast<std::size_t>(k)]);
            r[static_cast<std::size_t>(2 * k + 1)] = hls::bits<15, 8>(fields[static_cast<std::size_t>(k)]);
          }
          reply.next = r;
          reply_last.next = 7_c;
          reply_index.next = 0_c;
          link.next = l_reply;
        }).otherwise([&] { count_up(bad); });
      });
    }).elsewhen(link == l_arguments, [&] {
      hls::when(byte_in, [&] {
        // Bytes shift in from the top; the last one is not stored (it is `byte`).
        arguments.next = hls::cat(byte, hls::bits<47, 8>(arguments));
        argument_index.next = hls::wrap<uint<3>>(argument_index + 1_c);
        const bit is_process = command == hls::constant<link_command::process>{};
        hls::when(!is_process & (argument_index == 3_c), [&] {
          // W and R: address, then count (little-endian).
          const auto count = hls::cat(byte, hls::bits<47, 40>(arguments));
          address.next = hls::bits<39, 24>(arguments);
          write_target.next = hls::bit<38>(arguments);  // bit 14 of the address
          remaining.next = count;
          high_byte.next = 0_c;
          word_held.next = 0_c;
          hls::when(count == 0_c, [&] { link.next = l_command; })
              .elsewhen(command == hls::constant<link_command::write>{}, [&] { link.next = l_write; })
              .otherwise([&] { link.next = l_read; });
        });
        hls::when(is_process & (argument_index == 6_c), [&] {
          // P: seed (4 bytes), frame number (2), mode (1).
          seed.next = hls::bits<31, 0>(arguments);
          frame_number.next = hls::bits<47, 32>(arguments);
          sensor_on.next = byte == hls::constant<link_command::mode_sensor>{};
          hls::when((byte == hls::constant<link_command::mode_copy>{}) | (byte == hls::constant<link_command::mode_sensor>{}), [&] {
            px.next = 0_c;
            py.next = 0_c;
            step.next = 0_c;
            link.next = l_process;
          }).otherwise([&] {
            count_up(bad);
            link.next = l_command;
          });
        });
      });
    }).elsewhen(link == l_write, [&] {
      hls::when(byte_in, [&] {
        hls::when(!high_byte, [&] {
          low_byte.next = byte;
          high_byte.next = 1_c;
        }).otherwise([&] {
          high_byte.next = 0_c;
          // Into the upload or the command buffer; beyond them the word is dropped, counted.
          hls::when(write_ok, [&] {
            const auto pixel = hls::cat(byte, low_byte);
            write_go.next = 1_c;
            write_commands.next = write_target;
            write_address.next = address_low;
            write_pixel.next = pixel;
          }).otherwise([&] { count_up(dropped); });
          address.next = next_address;
          remaining.next = next_remaining;
          hls::when(remaining == 1_c, [&] { link.next = l_command; });
        });
      });
    }).elsewhen(link == l_read, [&] {
      // Read-back of the front buffer in the cycles the video leaves free; a word beyond the frame reads 0, counted.
      hls::when(read_now, [&] {
        read_go.next = 0_c;
        read_pending.next = 1_c;
        read_from.next = front;
      });
      hls::when(!word_held & !read_pending & !read_go, [&] {
        hls::when(address_ok, [&] { read_go.next = 1_c; }).otherwise([&] {
          word.next = 0_c;
          word_held.next = 1_c;
          high_byte.next = 0_c;
          count_up(dropped);
        });
      });
      hls::when(read_pending, [&] {
        read_pending.next = 0_c;
        word.next = hls::select(read_from, buffer[1].q(), buffer[0].q());
        word_held.next = 1_c;
        high_byte.next = 0_c;
      });
      hls::when(word_held, [&] {
        hls::when(can_send, [&] {
          send(hls::select(high_byte, hls::bits<15, 8>(word), hls::bits<7, 0>(word)));
          hls::when(!high_byte, [&] { high_byte.next = 1_c; }).otherwise([&] {
            word_held.next = 0_c;
            address.next = next_address;
            remaining.next = next_remaining;
            hls::when(remaining == 1_c, [&] { link.next = l_command; });
          });
        });
      });
    }).elsewhen(link == l_process, [&] {
      // The sensor stage, a pixel every 11 cycles: the 3x3 neighbours (edges repeat the
      // border) read from the upload buffer, the noise hash, then raster::sensor_pixel.
      std::array<uint<14>, 9> w = window;
      for (int k = 1; k <= 9; ++k) {
        hls::when(step == uint<4>(k), [&] { w[static_cast<std::size_t>(k - 1)] = hls::bits<13, 0>(upload.q()); });
      }
      window.next = w;
      step.next = hls::wrap<uint<4>>(step + 1_c);
      hls::when(step == hls::constant<process_steps - 1>{}, [&] {
        step.next = 0_c;
        out_address.next = hls::cat(py, px);
        px.next = hls::wrap<uint<7>>(px + 1_c);
        hls::when(px == 127_c, [&] { py.next = hls::wrap<uint<7>>(py + 1_c); });
        hls::when((px == 127_c) & (py == 127_c), [&] { finishing.next = 1_c; });
      });
      // The last pixel has left the sensor pipeline: done.
      hls::when(finishing & sensed.valid, [&] {
        finishing.next = 0_c;
        reply_one_byte(link_command::processed);
      });
    }).elsewhen(link == l_fill, [&] {
      hls::when(fill_unit->done, [&] { reply_one_byte(link_command::processed); });
    }).elsewhen(link == l_swap, [&] {
      hls::when(!swap_pending, [&] { reply_one_byte(link_command::swapped); });
    }).otherwise([&] {
      const auto& r = static_cast<const std::array<uint<8>, 8>&>(reply);
      uint<8> out = r[0];
      for (int k = 1; k < 8; ++k) hls::when(reply_index == uint<3>(k), [&] { out = r[static_cast<std::size_t>(k)]; });
      hls::when(can_send, [&] {
        send(out);
        reply_index.next = hls::wrap<uint<3>>(reply_index + 1_c);
        hls::when(reply_index == reply_last, [&] { link.next = l_command; });
      });
    });
    // The SPRAMs: the front one reads for the video inside the window and for the link
    // outside it; the back one takes the processed pixels; the upload buffer takes the
    // link's writes and serves the sensor stage's reads. Each address is a mux of registers.
    for (int b = 0; b < 2; ++b) {
      const bit is_front = b == 1 ? bit(front) : bit(!front);
      const auto addr = hls::select(is_front, hls::select(video_reads, source, address_low), out_address);
      auto& ram = buffer[static_cast<std::size_t>(b)];
      ram.access(addr, is_front & (video_reads | read_now), !is_front & out_go, out_pixel);
    }
    {
      const auto xs = raster::sensor_neighbours<video_mode::frame_side, uint<7>>(px);
      const auto ys = raster::sensor_neighbours<video_mode::frame_side, uint<7>>(py);
      uint<7> nx = px, ny = py;
      for (int k = 0; k < 9; ++k) {
        hls::when(step == uint<4>(k), [&] {
          nx = xs[static_cast<std::size_t>(k % 3)];
          ny = ys[static_cast<std::size_t>(k / 3)];
        });
      }
      const bit neighbour_read = (link == l_process) & (step < 9_c);
      // The fill's frame writes and memory reads come from its registers. Its last write
      // comes with its done, after busy has fallen; the link writes nothing until then.
      const bit fill_writes = fill_unit->frame_write;
      const auto upload_write_addr = hls::select(fill_writes, fill_unit->frame_addr, write_address);
      upload.access(hls::select(neighbour_read, hls::cat(ny, nx), upload_write_addr), neighbour_read,
                    (write_go & !write_commands) | fill_writes, hls::select(fill_writes, fill_unit->frame_data, write_pixel));
      commands.access(hls::select(fill_unit->busy, fill_unit->mem_addr, write_address), fill_unit->mem_read,
                      write_go & write_commands, write_pixel);
    }
    // A byte that arrives while the link is replying, processing or waiting for the swap is
    // lost: counted.
    hls::when(byte_in & ((link == l_read) | (link == l_swap) | (link == l_reply) | (link == l_process) | (link == l_fill)), [&] {
      count_up(bad);
    });

    tx = tx_unit->tx;
    dvi_de = de;
    dvi_hsync = hsync_n;
    dvi_vsync = vsync_n;
    dvi_r = grey;
    dvi_g = grey;
    dvi_b = grey;
    front_buffer = front;
    frames_shown = shown;
    bad_commands = bad;
    dropped_pixels = dropped;
    framing_errors = rx_unit->framing_errors;
  }
 public:

 private:
  // The error counts saturate rather than wrap: a count never reads as fewer errors.
  static void count_up(hls::reg<uint<16>>& r) { r.next = hls::saturate<uint<16>>(r + 1_c); }

  // Answers the host with one byte, then takes commands again.
  void reply_one_byte(int code) {
    std::array<uint<8>, 8> r = reply;
    r[0] = uint<8>(static_cast<unsigned>(code));
    reply.next = r;
    reply_last.next = 0_c;
    reply_index.next = 0_c;
    link.next = l_reply;
  }

  // One pixel clock: h, v and the source pixel under them (col * 480 + rem = (x - 80) * 128).
  // The tests are on h and v, not on h + 1 and v + 1, to keep the adders off the enables.
  void advance_video() {
    using M = video_mode;
    const bit end_of_line = h == hls::constant<M::h_total - 1>{};
    const auto column_step = column_rem + hls::constant<M::frame_side>{};
    const bit column_carry = column_step >= hls::constant<M::window>{};
    hls::when(end_of_line, [&] { h.next = 0_c; }).otherwise([&] { h.next = hls::wrap<uint<10>>(h + 1_c); });
    // Window flags, set and cleared by equalities (no magnitude comparators on the path).
    const bit at_left = h == hls::constant<M::left - 1>{};
    hls::when(at_left, [&] {
      stepping_columns.next = 1_c;
      window_columns.next = 1_c;
    });
    hls::when(h == hls::constant<M::left + M::window - 2>{}, [&] { stepping_columns.next = 0_c; });
    hls::when(h == hls::constant<M::left + M::window - 1>{}, [&] { window_columns.next = 0_c; });
    hls::when(at_left, [&] {
      column.next = 0_c;
      column_rem.next = 0_c;
    }).elsewhen(stepping_columns, [&] {
      column_rem.next = hls::wrap<uint<9>>(hls::select(column_carry, column_step - hls::constant<M::window>{}, column_step));
      column.next = hls::wrap<uint<7>>(column + column_carry);
    });
    hls::when(end_of_line, [&] {
      const bit end_of_frame = v == hls::constant<M::v_total - 1>{};
      const auto row_step = row_rem + hls::constant<M::frame_side>{};
      const bit row_carry = row_step >= hls::constant<M::window>{};
      const bit last_window_line = v == hls::constant<M::window - 1>{};
      hls::when(last_window_line, [&] { window_lines.next = 0_c; });
      hls::when(end_of_frame, [&] {
        v.next = 0_c;
        row.next = 0_c;
        row_rem.next = 0_c;
        window_lines.next = 1_c;
      }).otherwise([&] {
        v.next = hls::wrap<uint<10>>(v + 1_c);
        hls::when(window_lines & !last_window_line, [&] {
          row_rem.next = hls::wrap<uint<9>>(hls::select(row_carry, row_step - hls::constant<M::window>{}, row_step));
          row.next = hls::wrap<uint<7>>(row + row_carry);
        });
      });
      // Vertical blank begins: the only moment the front buffer may change.
      hls::when(last_window_line & swap_pending, [&] {
        front.next = !front;
        swap_pending.next = 0_c;
        shown.next = hls::wrap<uint<16>>(shown + 1_c);
      });
    });
  }

  int cycles_per_bit_;
};

}  // namespace tailor::board
