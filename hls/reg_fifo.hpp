// A small FIFO in registers for any port type: decouples two valid/ready stages.
#pragma once

#include <array>
#include <string>

#include "hls/hls.hpp"

namespace hls {

template <class T, int Depth, class D>
struct reg_fifo : block<D> {
  static_assert(Depth >= 1 && (Depth & (Depth - 1)) == 0, "reg_fifo: Depth must be a power of two");
  static constexpr int pointer_bits = clog2(Depth) + 1;
  static constexpr int slot_bits = clog2(Depth) > 0 ? clog2(Depth) : 1;
  using bit = uint<1, D>;
  using pointer = uint<pointer_bits, D>;
  using slot = uint<slot_bits, D>;

  stream_in<T> push{this, "push"};
  stream_out<T> pop{this, "pop"};
  out<bit> empty{this, "empty"};
  reg<std::array<T, Depth>> slots{this, "slots"};
  reg<pointer> head{this, "head", constant<0>{}};
  reg<pointer> tail{this, "tail", constant<0>{}};

  explicit reg_fifo(std::string name = "fifo") : name_(std::move(name)) {}
  std::string module_name() const override { return name_ + "_d" + std::to_string(Depth); }
  std::string purpose() const override { return "register FIFO of " + std::to_string(Depth) + " entries"; }
  std::string source_header() const override { return "hls/reg_fifo.hpp"; }
  std::string timing() const override { return "a pushed item can pop the next cycle; one push and one pop a cycle"; }

 protected:
  void behaviour() override {
    using namespace hls::literals;
    const auto used = wrap<pointer>(tail - head);
    const bit is_empty = used == 0_c;
    push.ready = used < constant<Depth>{};
    pop.valid = !is_empty;
    empty = is_empty;
    const auto& s = static_cast<const std::array<T, Depth>&>(slots);
    T front = s[0];
    for (int i = 1; i < Depth; ++i) when(wrap<slot>(head) == slot(i), [&] { front = s[i]; });
    pop.data = front;
    when(push.fire(), [&] {
      auto next = s;
      for (int i = 0; i < Depth; ++i) when(wrap<slot>(tail) == slot(i), [&] { next[i] = push.data; });
      slots.next = next;
      tail.next = wrap<pointer>(tail + 1_c);
    });
    when(pop.fire(), [&] { head.next = wrap<pointer>(head + 1_c); });
  }
 public:

 private:
  std::string name_;
};

}  // namespace hls
