// A FIFO on block RAM example: valid/ready in and out, first word fall-through.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::examples {

using namespace hls::literals;

// Capacity is Depth words in the RAM plus one in the output register. The RAM never
// reads the word being written (a read needs a stored word, a write a free one), so its
// read-during-write rule is `undefined`: no bypass logic, and the value domain checks it.
template <int Width, int Depth, class D>
struct fifo : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  static_assert(Depth >= 2 && (Depth & (Depth - 1)) == 0, "fifo: Depth must be a power of two");
  static constexpr int addr_width = hls::clog2(Depth);
  static constexpr int count_width = addr_width + 1;  // holds Depth + 1

  hls::stream_in<uint<Width>> push{this, "push"};
  hls::stream_out<uint<Width>> pop{this, "pop"};
  hls::out<uint<count_width>> count{this, "count"};

  hls::ram<uint<Width>, Depth> mem{this, "mem", hls::memory_kind::block_ram, hls::read_during_write::undefined};
  hls::reg<uint<addr_width + 1>> write_pointer{this, "write_pointer", 0_c};
  hls::reg<uint<addr_width + 1>> read_pointer{this, "read_pointer", 0_c};
  hls::reg<bit> head_valid{this, "head_valid", 0_c};

  std::string module_name() const override {
    return "fifo_w" + std::to_string(Width) + "_d" + std::to_string(Depth);
  }
  std::string purpose() const override { return "FIFO on block RAM with a registered head (example)"; }
  std::string timing() const override {
    return "a word pushed in cycle t can pop from cycle t+2; one push and one pop per cycle";
  }

 protected:
  void behaviour() override {
    const auto stored = hls::name(hls::wrap<uint<addr_width + 1>>(write_pointer - read_pointer), "stored");
    const bit full = hls::name(stored == hls::constant<Depth>{}, "full");
    const bit empty = hls::name(stored == 0_c, "empty");

    push.ready = !full;
    pop.valid = head_valid;
    pop.data = mem.q();
    count = hls::wrap<uint<count_width>>(stored + head_valid);

    const bit take = hls::name(pop.valid & pop.ready, "take");
    const bit refill = hls::name((!head_valid | take) & !empty, "refill");

    hls::when(push.fire(), [&] {
      mem.write(hls::wrap<uint<addr_width>>(write_pointer), push.data);
      write_pointer.next = hls::wrap<uint<addr_width + 1>>(write_pointer + 1_c);
    });
    hls::when(refill, [&] {
      mem.read(hls::wrap<uint<addr_width>>(read_pointer));
      read_pointer.next = hls::wrap<uint<addr_width + 1>>(read_pointer + 1_c);
      head_valid.next = 1_c;
    }).elsewhen(take, [&] { head_valid.next = 0_c; });
  }
};

}  // namespace tailor::examples
