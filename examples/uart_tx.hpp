// A finite-state machine example: an 8N1 UART transmitter fed by a valid/ready byte stream.
#pragma once

#include <stdexcept>
#include <string>

#include "hls/hls.hpp"

namespace tailor::examples {

using namespace hls::literals;

template <class D>
struct uart_tx : hls::block<D> {
  HLS_BLOCK_TYPES(D);

  // States of the line: idle (high), start bit, 8 data bits LSB first, stop bit.
  HLS_STATES(phase, idle, start, data, stop);

  explicit uart_tx(int cycles_per_bit = 4) : cycles_per_bit_(cycles_per_bit) {
    if (cycles_per_bit < 2 || cycles_per_bit > 65535) {
      throw std::invalid_argument("uart_tx: cycles_per_bit must be in 2..65535, got " + std::to_string(cycles_per_bit));
    }
  }

  hls::stream_in<uint<8>> byte{this, "byte"};
  hls::out<bit> tx{this, "tx"};
  hls::out<bit> busy{this, "busy"};

  hls::reg<uint<2>> state{this, "state", phase::idle};
  hls::reg<uint<16>> cycles_left{this, "cycles_left", 0_c};
  hls::reg<bit> bit_done{this, "bit_done", 0_c};  // cycles_left == 0, registered (keeps the compare off the enables)
  hls::reg<uint<3>> bit_index{this, "bit_index", 0_c};
  hls::reg<uint<8>> shift{this, "shift", 0_c};

  std::string module_name() const override { return "uart_tx_c" + std::to_string(cycles_per_bit_); }
  std::string source_header() const override { return "examples/uart_tx.hpp"; }
  std::string purpose() const override { return "8N1 UART transmitter (finite-state machine example)"; }
  std::string timing() const override {
    return "one bit every " + std::to_string(cycles_per_bit_) + " cycles; a byte takes " +
           std::to_string(10 * cycles_per_bit_) + " cycles; byte_ready is high only when idle";
  }

 protected:
  void behaviour() override {
    const uint<16> last_cycle(cycles_per_bit_ - 1);
    const uint<16> countdown = hls::name(hls::wrap<uint<16>>(cycles_left - 1_c), "countdown");
    // bit_done follows cycles_left: reloads are at least 1, so only a countdown reaches 0.
    bit_done.next = 0_c;

    byte.ready = state == phase::idle;
    busy = state != phase::idle;
    tx = 1_c;

    hls::when(state == phase::idle, [&] {
      hls::when(byte.valid, [&] {
        shift.next = byte.data;
        state.next = phase::start;
        cycles_left.next = last_cycle;
      });
    }).elsewhen(state == phase::start, [&] {
      tx = 0_c;
      hls::when(bit_done, [&] {
        state.next = phase::data;
        cycles_left.next = last_cycle;
        bit_index.next = 0_c;
      }).otherwise([&] {
        cycles_left.next = countdown;
        bit_done.next = hls::name(cycles_left == 1_c, "bit_ends");
      });
    }).elsewhen(state == phase::data, [&] {
      tx = hls::bit<0>(shift);
      hls::when(bit_done, [&] {
        shift.next = shift >> 1;
        cycles_left.next = last_cycle;
        hls::when(hls::name(bit_index == 7_c, "last_bit"), [&] { state.next = phase::stop; }).otherwise([&] {
          bit_index.next = hls::wrap<uint<3>>(bit_index + 1_c);
        });
      }).otherwise([&] {
        cycles_left.next = countdown;
        bit_done.next = hls::name(cycles_left == 1_c, "bit_ends");
      });
    }).otherwise([&] {
      hls::when(bit_done, [&] { state.next = phase::idle; }).otherwise([&] {
        cycles_left.next = countdown;
        bit_done.next = hls::name(cycles_left == 1_c, "bit_ends");
      });
    });
  }
 public:

 private:
  int cycles_per_bit_;
};

}  // namespace tailor::examples
