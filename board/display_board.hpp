// The board core of the iCEBreaker build: a UART host link; the four SPRAMs as a command
// buffer, an upload buffer and two 128x128x16 frame buffers (double-buffered, swapped only
// at vertical blank); the serial fill (raster/serial_fill_unit.hpp) from the command buffer's
// spans and triangles into the upload buffer; the infrared sensor stage (sensor_stage.hpp)
// from the upload buffer into the back buffer; and 640x480 video out (video_out.hpp) that
// shows the front buffer scaled up to 480x480 (as InfiniteReality's display hardware
// resizes a smaller frame buffer). This block is the link and the memories' ports; the
// rest are its children.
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
#include "board/sensor_stage.hpp"
#include "board/uart_rx.hpp"
#include "board/video_mode.hpp"
#include "board/video_out.hpp"
#include "examples/uart_tx.hpp"
#include "raster/serial_fill_unit.hpp"

namespace tailor::board {

using namespace hls::literals;

template <class D>
struct display_board : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  static constexpr int pixels = video_mode::frame_side * video_mode::frame_side;  // 16384: one SPRAM
  static_assert(pixels == link_command::frame_pixels, "the link protocol addresses the board's frame");
  using pixel_addr = uint<video_mode::pixel_addr_bits>;

  // Link states.
  HLS_STATES(link_phase, command, arguments, write, read, swap, reply, process, fill);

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
  hls::instance<sensor_stage<D>> sensor{this, "sensor"};
  hls::instance<video_out<D>> video{this, "video"};

  // Link.
  hls::reg<uint<3>> link{this, "link", link_phase::command};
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
    rx_unit->rx = rx;
    rx_unit.tick();
    tx_unit.tick();
    fill_unit->start = fill_go;
    fill_unit->mem_rdata = commands.q();
    fill_unit.tick();
    const bit byte_in = rx_unit->byte_valid;
    const auto& byte = rx_unit->byte_data;
    const bit command_in = (link == link_phase::command) & byte_in;

    video->buffer_q = std::array<uint<16>, 2>{buffer[0].q(), buffer[1].q()};
    video->swap = command_in & (byte == hls::constant<link_command::swap>{});
    video.tick();

    // The sensor stage takes its parameters from a 'P' command's last byte, and runs in the
    // link's process state.
    const bit process_arguments = (link == link_phase::arguments) & byte_in & (command == hls::constant<link_command::process>{}) &
                                  (argument_index == 6_c);
    sensor->configure = process_arguments;
    sensor->seed = hls::bits<31, 0>(arguments);
    sensor->frame_number = hls::bits<47, 32>(arguments);
    sensor->sensor_on = byte == hls::constant<link_command::mode_sensor>{};
    sensor->start = process_arguments & known_mode(byte);
    sensor->active = link == link_phase::process;
    sensor->upload_q = upload.q();
    sensor.tick();

    const bit read_now = read_go & !video->reads;  // read-back takes the cycles the video leaves
    run_link(byte_in, byte, read_now);
    access_memories(read_now);
    // A byte that arrives while the link is replying, processing or waiting for the swap is
    // lost: counted.
    hls::when(byte_in & ((link == link_phase::read) | (link == link_phase::swap) | (link == link_phase::reply) | (link == link_phase::process) | (link == link_phase::fill)), [&] {
      count_up(bad);
    });

    tx = tx_unit->tx;
    dvi_de = video->de;
    dvi_hsync = video->hsync_n;
    dvi_vsync = video->vsync_n;
    dvi_r = video->grey;
    dvi_g = video->grey;
    dvi_b = video->grey;
    front_buffer = video->front_buffer;
    frames_shown = video->frames_shown;
    bad_commands = bad;
    dropped_pixels = dropped;
    framing_errors = rx_unit->framing_errors;
  }

 private:
  // The error counts saturate rather than wrap: a count never reads as fewer errors.
  static void count_up(hls::reg<uint<16>>& r) { r.next = hls::saturate<uint<16>>(r + 1_c); }

  static bit known_mode(const uint<8>& mode) {
    return (mode == hls::constant<link_command::mode_copy>{}) | (mode == hls::constant<link_command::mode_sensor>{});
  }

  // The link: a command byte, its arguments, then the command's own state.
  void run_link(const bit& byte_in, const uint<8>& byte, const bit& read_now) {
    // Bytes to the host go through a one-byte register, so the link's state logic does not
    // reach into the transmitter's reload logic in the same cycle.
    tx_unit->byte.valid = tx_full;
    tx_unit->byte.data = tx_byte;
    hls::when(tx_unit->byte.fire(), [&] { tx_full.next = 0_c; });
    const bit can_send = !tx_full;
    const auto next_address = hls::wrap<uint<16>>(address + 1_c);
    const auto next_remaining = hls::wrap<uint<16>>(remaining - 1_c);
    // SPRAM requests are registered first, so each enable and address is a function of
    // registers only (the SPRAMs sit far from the logic on the UP5K).
    write_go.next = 0_c;
    fill_go.next = 0_c;
    hls::when(link == link_phase::command, [&] {
      hls::when(byte_in, [&] { take_command(byte); });
    }).elsewhen(link == link_phase::arguments, [&] {
      hls::when(byte_in, [&] { take_argument(byte); });
    }).elsewhen(link == link_phase::write, [&] {
      hls::when(byte_in, [&] { take_write_byte(byte, next_address, next_remaining); });
    }).elsewhen(link == link_phase::read, [&] {
      read_back(read_now, can_send, next_address, next_remaining);
    }).elsewhen(link == link_phase::process, [&] {
      hls::when(sensor->done, [&] { reply_one_byte(link_command::processed); });
    }).elsewhen(link == link_phase::fill, [&] {
      hls::when(fill_unit->done, [&] { reply_one_byte(link_command::processed); });
    }).elsewhen(link == link_phase::swap, [&] {
      hls::when(!video->swap_pending, [&] { reply_one_byte(link_command::swapped); });
    }).otherwise([&] { send_reply(can_send); });
  }

  // A command byte: the commands with arguments wait for them; 'F', 'S' and 'Q' start now.
  void take_command(const uint<8>& byte) {
    command.next = byte;
    hls::when((byte == hls::constant<link_command::write>{}) | (byte == hls::constant<link_command::read>{}) |
                  (byte == hls::constant<link_command::process>{}), [&] {
      link.next = link_phase::arguments;
      argument_index.next = 0_c;
    }).elsewhen(byte == hls::constant<link_command::fill>{}, [&] {
      link.next = link_phase::fill;
      fill_go.next = 1_c;
    }).elsewhen(byte == hls::constant<link_command::swap>{}, [&] {
      link.next = link_phase::swap;  // the video holds the swap until vertical blank
    }).elsewhen(byte == hls::constant<link_command::status>{}, [&] {
      std::array<uint<8>, 8> r;
      const std::array<uint<16>, 4> fields{video->frames_shown, bad, dropped, rx_unit->framing_errors};
      for (int k = 0; k < 4; ++k) {
        r[static_cast<std::size_t>(2 * k)] = hls::bits<7, 0>(fields[static_cast<std::size_t>(k)]);
        r[static_cast<std::size_t>(2 * k + 1)] = hls::bits<15, 8>(fields[static_cast<std::size_t>(k)]);
      }
      reply.next = r;
      reply_last.next = 7_c;
      reply_index.next = 0_c;
      link.next = link_phase::reply;
    }).otherwise([&] { count_up(bad); });
  }

  // An argument byte of 'W', 'R' (address, count) or 'P' (seed, frame number, mode).
  void take_argument(const uint<8>& byte) {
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
      hls::when(count == 0_c, [&] { link.next = link_phase::command; })
          .elsewhen(command == hls::constant<link_command::write>{}, [&] { link.next = link_phase::write; })
          .otherwise([&] { link.next = link_phase::read; });
    });
    hls::when(is_process & (argument_index == 6_c), [&] {
      // P: the sensor stage has taken its parameters (seed 4 bytes, frame number 2, mode 1).
      hls::when(known_mode(byte), [&] { link.next = link_phase::process; }).otherwise([&] {
        count_up(bad);
        link.next = link_phase::command;
      });
    });
  }

  // A byte of a 'W': two make a word for the upload or the command buffer.
  void take_write_byte(const uint<8>& byte, const uint<16>& next_address, const uint<16>& next_remaining) {
    // A write stays in the buffer it started in (upload: below 0x4000, command: 0x4000 up).
    const bit write_ok = hls::bits<15, 14>(address) == hls::cat(uint<1>(0_c), write_target);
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
        write_address.next = address_low();
        write_pixel.next = pixel;
      }).otherwise([&] { count_up(dropped); });
      address.next = next_address;
      remaining.next = next_remaining;
      hls::when(remaining == 1_c, [&] { link.next = link_phase::command; });
    });
  }

  // An 'R': read-back of the front buffer in the cycles the video leaves free; a word beyond
  // the frame reads 0, counted.
  void read_back(const bit& read_now, const bit& can_send, const uint<16>& next_address, const uint<16>& next_remaining) {
    const bit address_ok = hls::bits<15, 14>(address) == 0_c;  // < 16384, without a carry chain
    hls::when(read_now, [&] {
      read_go.next = 0_c;
      read_pending.next = 1_c;
      read_from.next = video->front_buffer;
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
          hls::when(remaining == 1_c, [&] { link.next = link_phase::command; });
        });
      });
    });
  }

  // The reply's bytes, one at a time as the transmitter takes them.
  void send_reply(const bit& can_send) {
    const auto& r = static_cast<const std::array<uint<8>, 8>&>(reply);
    uint<8> out = r[0];
    for (int k = 1; k < 8; ++k) hls::when(reply_index == uint<3>(k), [&] { out = r[static_cast<std::size_t>(k)]; });
    hls::when(can_send, [&] {
      send(out);
      reply_index.next = hls::wrap<uint<3>>(reply_index + 1_c);
      hls::when(reply_index == reply_last, [&] { link.next = link_phase::command; });
    });
  }

  void send(const uint<8>& b) {
    tx_full.next = 1_c;
    tx_byte.next = b;
  }

  // Answers the host with one byte, then takes commands again.
  void reply_one_byte(int code) {
    std::array<uint<8>, 8> r = reply;
    r[0] = uint<8>(static_cast<unsigned>(code));
    reply.next = r;
    reply_last.next = 0_c;
    reply_index.next = 0_c;
    link.next = link_phase::reply;
  }

  pixel_addr address_low() const { return hls::bits<13, 0>(address); }

  // The SPRAMs: the front one reads for the video inside the window and for the link
  // outside it; the back one takes the processed pixels; the upload buffer takes the
  // link's writes and the fill's pixels, and serves the sensor stage's reads. Each address
  // is a mux of registers.
  void access_memories(const bit& read_now) {
    const bit front = video->front_buffer;
    for (int b = 0; b < 2; ++b) {
      const bit is_front = b == 1 ? front : bit(!front);
      const auto addr = hls::select(is_front, hls::select(video->reads, video->source, address_low()), sensor->write_address);
      auto& ram = buffer[static_cast<std::size_t>(b)];
      ram.access(addr, is_front & (video->reads | read_now), !is_front & sensor->write, sensor->write_pixel);
    }
    // The fill's frame writes and memory reads come from its registers. Its last write
    // comes with its done, after busy has fallen; the link writes nothing until then.
    const bit fill_writes = fill_unit->frame_write;
    const auto upload_write_addr = hls::select(fill_writes, fill_unit->frame_addr, write_address);
    upload.access(hls::select(sensor->read, sensor->read_address, upload_write_addr), sensor->read,
                  (write_go & !write_commands) | fill_writes, hls::select(fill_writes, fill_unit->frame_data, write_pixel));
    commands.access(hls::select(fill_unit->busy, fill_unit->mem_addr, write_address), fill_unit->mem_read,
                    write_go & write_commands, write_pixel);
  }

  int cycles_per_bit_;
};

}  // namespace tailor::board
