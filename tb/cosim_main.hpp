// The main of a block's three-view co-simulation test (what tailor_add_block builds): the cycle
// model, the netlist interpreter and the Verilated RTL on random stream stimulus.
#pragma once

#include <cstdio>
#include <exception>

#include "tb/cosim.hpp"
#include "tb/rtl_view.hpp"

namespace tailor::tb {

template <template <class> class B, class Adapter, class... Args>
int cosim_main(const cosim_options& options, const random_options& random, const Args&... args) {
  try {
    const auto c = block_cosim<B>(args...).template with_rtl<Adapter, rtl_view>();
    return cosim_exit_status(c.run(options, std::nullopt, random), options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cosim: %s\n", e.what());
    return 2;
  }
}

}  // namespace tailor::tb
