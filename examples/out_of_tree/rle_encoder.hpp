// A run-length encoder on valid/ready streams: bytes in, (byte, count, last) runs out.
#pragma once

#include <stdexcept>
#include <string>

#include "hls/hls.hpp"

namespace rle {

using namespace hls::literals;

// One packet's byte; `last` closes the run that it ends, so a packet's runs never merge with
// the next packet's.
template <class D>
struct symbol {
  hls::uint<8, D> byte;
  hls::uint<1, D> last;
  HLS_FIELDS(byte, last)
};

// `count` repeats of `byte`; `last` marks the packet's final run.
template <class D>
struct run {
  hls::uint<8, D> byte;
  hls::uint<8, D> count;
  hls::uint<1, D> last;
  HLS_FIELDS(byte, count, last)
};

// Consecutive equal bytes become one run of at most max_count. The run being counted lives
// in registers; a finished run waits in a one-entry output slot, so a byte is taken every cycle
// that the slot is free or being emptied, except the one cycle that flushes a packet's last run.
template <class D>
struct encoder : hls::block<D> {
  HLS_BLOCK_TYPES(D);

  hls::stream_in<symbol<D>> in{this, "in"};
  hls::stream_out<run<D>> out{this, "out"};

  hls::reg<bit> counting{this, "counting", 0_c};  // a run is being counted
  hls::reg<run<D>> current{this, "current"};
  hls::reg<bit> full{this, "full", 0_c};           // the output slot holds a finished run
  hls::reg<run<D>> slot{this, "slot"};

  explicit encoder(int max_count = 255) : max_count_(max_count) {
    if (max_count < 2 || max_count > 255) {
      throw std::invalid_argument("rle::encoder: max_count must be in 2..255, got " + std::to_string(max_count));
    }
  }
  std::string module_name() const override { return "rle_encoder_m" + std::to_string(max_count_); }
  std::string purpose() const override { return "run-length encoder, runs of at most " + std::to_string(max_count_); }

 protected:
  void behaviour() override {
    const uint<8> max_count(max_count_);
    const bit slot_free = ~full | out.ready;
    // The packet's last byte is counted: its run goes out next, before any new byte.
    const bit closing = counting & current.last;
    in.ready = slot_free & ~closing;
    out.valid = full;
    out.data = slot;

    hls::when(out.fire(), [&] { full.next = 0_c; });
    hls::when(closing & slot_free, [&] {
      slot.next = current;
      full.next = 1_c;
      counting.next = 0_c;
    }).elsewhen(in.fire(), [&] {
      const bit extends = counting & (in.data.byte == current.byte) & (current.count != max_count);
      hls::when(extends, [&] {
        current.next.count = hls::wrap<uint<8>>(current.count + 1_c);
        current.next.last = in.data.last;
      }).otherwise([&] {
        hls::when(counting, [&] {
          slot.next = current;
          full.next = 1_c;
        });
        current.next = run<D>{in.data.byte, 1_c, in.data.last};
        counting.next = 1_c;
      });
    });
  }

 private:
  int max_count_;
};

}  // namespace rle
