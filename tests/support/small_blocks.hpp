// Small blocks, one construct each, for the block tests and the golden Verilog tests.
#pragma once

#include <string>

#include "hls/hls.hpp"

namespace tailor::test {

using namespace hls::literals;

// A register and when/elsewhen/otherwise: a saturating up/down counter.
template <class D>
struct counter : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<bit> up{this, "up"};
  hls::in<bit> down{this, "down"};
  hls::out<uint<4>> value{this, "value"};
  hls::out<bit> at_limit{this, "at_limit"};
  hls::reg<uint<4>> count{this, "count", 5_c};
  std::string module_name() const override { return "counter"; }
  std::string purpose() const override { return "saturating up/down counter"; }
  void tick() override {
    hls::when(up & (count != 15_c), [&] { count.next = hls::wrap<uint<4>>(count + 1_c); })
        .elsewhen(down & (count != 0_c), [&] { count.next = hls::wrap<uint<4>>(count - 1_c); });
    value = count;
    hls::when(count == 15_c, [&] { at_limit = 1_c; }).elsewhen(count == 0_c, [&] { at_limit = 1_c; });
  }
};

// A plain local variable assigned in branches (a multiplexer in hardware), and names.
template <class D>
struct chooser : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<2>> sel{this, "sel"};
  hls::in<sint<8>> a{this, "a"};
  hls::in<sint<8>> b{this, "b"};
  hls::out<sint<10>> y{this, "y"};
  std::string module_name() const override { return "chooser"; }
  void tick() override {
    hls::scope s{"pick"};
    sint<10> choice = a;
    hls::when(sel == 1_c, [&] { choice = b; })
        .elsewhen(sel == 2_c, [&] { choice = hls::name(a + b, "sum"); })
        .elsewhen(sel == 3_c, [&] {
          choice = -a;
          hls::when(a == -128_c, [&] { choice = 0_c; });  // nested: the last assignment wins
        });
    y = choice;
  }
};

// A two-stage pipeline where one operand crosses both stages.
template <class D>
struct scaler : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::stream_in<uint<8>> in{this, "in"};
  hls::stream_out<uint<12>> out{this, "out"};
  hls::in<uint<4>> gain{this, "gain"};
  hls::pipeline<D> pipe{this, "scale", 2};
  std::string module_name() const override { return "scaler"; }
  std::string timing() const override { return "latency 2, one item per cycle"; }
  void tick() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) {
      auto scaled = hls::name(in.data * gain, "scaled");
      p.stage();
      auto shifted = hls::name(scaled >> 1, "halved");
      p.stage();
      return hls::wrap<uint<12>>(shifted + in.data);  // in.data is delayed two stages
    });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
  }
};

// Both RAM templates: a block RAM (read-first) and a single-port SPRAM.
template <class D>
struct memories : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<uint<4>> addr{this, "addr"};
  hls::in<uint<8>> data{this, "data"};
  hls::in<bit> write{this, "write"};
  hls::out<uint<8>> from_bram{this, "from_bram"};
  hls::out<uint<8>> from_spram{this, "from_spram"};
  hls::ram<uint<8>, 16> bram{this, "bram"};
  hls::ram<uint<8>, 16> spram{this, "spram", hls::memory_kind::spram};
  std::string module_name() const override { return "memories"; }
  void tick() override {
    bram.read(addr);
    hls::when(write, [&] {
      bram.write(hls::wrap<uint<4>>(addr + 1_c), data);
      spram.write(addr, data);
    }).otherwise([&] { spram.read(addr); });
    from_bram = bram.q();
    from_spram = spram.q();
  }
};

// A parent with two identical children (one module definition, two instances).
template <class D>
struct counter_pair : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  hls::in<bit> up{this, "up"};
  hls::out<uint<5>> total{this, "total"};
  hls::instance<counter<D>> left{this, "left"};
  hls::instance<counter<D>> right{this, "right"};
  std::string module_name() const override { return "counter_pair"; }
  void tick() override {
    left->up = up;
    left.tick();
    right->down = up;  // right->up stays undriven: zero
    right.tick();
    total = left->value + right->value;
  }
};

}  // namespace tailor::test
