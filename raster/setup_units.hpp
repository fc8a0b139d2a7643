// The two setup units: parallel (every micro-step at once, one triangle a cycle, pipelined
// by phase) and serial (one micro-step a cycle through one shared 34x34 multiplier).
#pragma once

#include <string>

#include "raster/setup.hpp"

namespace tailor::raster {

using namespace hls::literals;

inline constexpr int setup_parallel_stages = setup_phase_count - 1;

template <class C, class D>
struct setup_parallel : hls::block<D> {
  hls::stream_in<input_triangle<C, D>> in{this, "triangle"};
  hls::stream_out<triangle_record<C, D>> out{this, "record"};
  hls::pipeline<D> pipe{this, "setup", setup_parallel_stages};

  std::string module_name() const override { return std::string("setup_parallel_") + C::name; }
  std::string source_header() const override { return "raster/setup_units.hpp"; }
  std::string purpose() const override { return "polygon setup, all micro-steps in parallel, pipelined by phase"; }
  std::string timing() const override {
    return "latency " + std::to_string(setup_parallel_stages) + " cycles, one triangle per cycle";
  }
 protected:
  void behaviour() override {
    auto r = pipe.run(in.valid, out.ready, [&](auto& p) { return run_setup<C>(in.data, [&](int) { p.stage(); }); });
    out.valid = r.valid;
    out.data = r.data;
    in.ready = r.ready;
  }
};

// Wide enough for every operand of the setup's products at a configuration's widths.
template <class C>
inline constexpr int serial_multiplier_width = std::max({34, formats<C>::gradient, formats<C>::weight});

template <class C, class D>
struct setup_serial : hls::block<D> {
  using bit = hls::uint<1, D>;
  using operand = hls::sint<serial_multiplier_width<C>, D>;
  static constexpr int step_bits = hls::clog2(setup_steps<C>::count + 1);

  hls::stream_in<input_triangle<C, D>> in{this, "triangle"};
  hls::stream_out<triangle_record<C, D>> out{this, "record"};
  hls::reg<setup_state<C, D>> state{this, "state"};
  hls::reg<hls::uint<step_bits, D>> step{this, "step"};  // the step to run; count: idle or done
  hls::reg<bit> busy{this, "busy", 0_c};
  hls::reg<bit> done{this, "done", 0_c};

  std::string module_name() const override { return std::string("setup_serial_") + C::name; }
  std::string source_header() const override { return "raster/setup_units.hpp"; }
  std::string purpose() const override { return "polygon setup, one micro-step per cycle through one multiplier"; }
  std::string timing() const override {
    return std::to_string(setup_steps<C>::count + 1) + " cycles per triangle (one to load, one per micro-step); "
           "the record waits on out_ready";
  }

 protected:
  void behaviour() override {
    in.ready = !busy & !done;
    out.valid = done;
    out.data = setup_result(static_cast<const setup_state<C, D>&>(state));

    // The shared multiplier: each step offers its operands when it is the current one.
    operand a{}, b{};
    for (int k = 0; k < setup_steps<C>::count; ++k) {
      hls::when(busy & (step == hls::uint<step_bits, D>(k)), [&] {
        setup_state<C, D> scratch = state;
        setup_step<C>(k, scratch, [&](const auto& x, const auto& y) {
          a = operand(x);
          b = operand(y);
          return x * y;  // not used: the product comes from the shared multiplier
        });
      });
    }
    const auto product = hls::name(a * b, "product");
    for (int k = 0; k < setup_steps<C>::count; ++k) {
      hls::when(busy & (step == hls::uint<step_bits, D>(k)), [&] {
        setup_state<C, D> next = state;
        setup_step<C>(k, next, [&](const auto&, const auto&) { return product; });
        const hls::scope step_scope{"step", k};
        hls::name_fields(next);  // what step k computes, by the field it goes to
        hls::assign_changed(state.next, next, static_cast<const setup_state<C, D>&>(state));
      });
    }
    hls::when(in.fire(), [&] {
      setup_state<C, D> loaded;
      loaded.in = in.data;
      state.next = loaded;
      step.next = 0_c;
      busy.next = 1_c;
    });
    hls::when(busy, [&] {
      step.next = hls::wrap<hls::uint<step_bits>>(step + 1_c);
      hls::when(step == hls::constant<setup_steps<C>::count - 1>{}, [&] {
        busy.next = 0_c;
        done.next = 1_c;
      });
    });
    hls::when(out.fire(), [&] { done.next = 0_c; });
  }
};

}  // namespace tailor::raster
