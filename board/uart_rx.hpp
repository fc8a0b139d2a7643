// An 8N1 UART receiver: the line synchronised through two flops, each bit sampled at its
// middle, a byte out as a one-cycle pulse (a UART cannot be held off), framing errors counted.
#pragma once

#include <stdexcept>
#include <string>

#include "hls/hls.hpp"

namespace tailor::board {

using namespace hls::literals;

template <class D>
struct uart_rx : hls::block<D> {
  HLS_BLOCK_TYPES(D);

  // States: waiting for a start bit, in the start bit, 8 data bits LSB first, stop bit.
  HLS_STATES(phase, idle, start, data, stop);

  explicit uart_rx(int cycles_per_bit = 4) : cycles_per_bit_(cycles_per_bit) {
    if (cycles_per_bit < 4 || cycles_per_bit > 65535) {
      throw std::invalid_argument("uart_rx: cycles_per_bit must be in 4..65535, got " + std::to_string(cycles_per_bit));
    }
  }

  hls::in<bit> rx{this, "rx"};
  hls::out<bit> byte_valid{this, "byte_valid"};
  hls::out<uint<8>> byte_data{this, "byte_data"};
  hls::out<uint<16>> framing_errors{this, "framing_errors"};

  hls::reg<uint<2>> sync{this, "sync", 3_c};  // the line through two flops (idle high)
  hls::reg<uint<2>> state{this, "state", phase::idle};
  hls::reg<uint<16>> cycles_left{this, "cycles_left", 0_c};
  hls::reg<bit> sample_now{this, "sample_now", 0_c};  // cycles_left == 0, registered (off the enables)
  hls::reg<uint<3>> bit_index{this, "bit_index", 0_c};
  hls::reg<uint<8>> shift{this, "shift", 0_c};
  hls::reg<bit> done{this, "done", 0_c};
  hls::reg<uint<16>> errors{this, "errors", 0_c};

  std::string module_name() const override { return "uart_rx_c" + std::to_string(cycles_per_bit_); }
  std::string source_header() const override { return "board/uart_rx.hpp"; }
  std::string purpose() const override { return "8N1 UART receiver, bits sampled mid-bit, framing errors counted"; }
  std::string timing() const override {
    return "one bit every " + std::to_string(cycles_per_bit_) +
           " cycles, sampled mid-bit on the line seen through two flops; byte_valid pulses for one cycle after the "
           "stop bit's sample";
  }

 protected:
  void behaviour() override {
    const uint<16> full_bit(cycles_per_bit_ - 1);
    const uint<16> half_bit(cycles_per_bit_ / 2 - 1);
    const bit line = hls::name(hls::bit<1>(sync), "line");
    const auto countdown = hls::name(hls::wrap<uint<16>>(cycles_left - 1_c), "countdown");
    // sample_now follows cycles_left: reloads are at least 1 (cycles_per_bit >= 4), so only a
    // countdown reaches 0.
    sample_now.next = 0_c;
    auto count_down = [&] {
      cycles_left.next = countdown;
      sample_now.next = hls::name(cycles_left == 1_c, "last_cycle");
    };

    sync.next = hls::cat(hls::bit<0>(sync), rx);
    byte_valid = done;
    byte_data = shift;
    framing_errors = errors;
    done.next = 0_c;

    hls::when(state == phase::idle, [&] {
      hls::when(!line, [&] {
        state.next = phase::start;
        cycles_left.next = half_bit;
      });
    }).elsewhen(state == phase::start, [&] {
      // Middle of the start bit: a glitch shorter than half a bit goes back to idle.
      hls::when(sample_now, [&] {
        hls::when(line, [&] { state.next = phase::idle; }).otherwise([&] {
          state.next = phase::data;
          bit_index.next = 0_c;
          cycles_left.next = full_bit;
        });
      }).otherwise(count_down);
    }).elsewhen(state == phase::data, [&] {
      hls::when(sample_now, [&] {
        shift.next = hls::cat(line, hls::bits<7, 1>(shift));
        cycles_left.next = full_bit;
        hls::when(hls::name(bit_index == 7_c, "last_bit"), [&] { state.next = phase::stop; }).otherwise([&] {
          bit_index.next = hls::wrap<uint<3>>(bit_index + 1_c);
        });
      }).otherwise(count_down);
    }).otherwise([&] {
      hls::when(sample_now, [&] {
        state.next = phase::idle;
        hls::when(line, [&] { done.next = 1_c; }).otherwise([&] {
          errors.next = hls::saturate<uint<16>>(errors + 1_c);
        });
      }).otherwise(count_down);
    });
  }
 public:

 private:
  int cycles_per_bit_;
};

}  // namespace tailor::board
