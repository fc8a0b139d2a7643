// The example blocks as the generator lists them, with their parameters and shipped variants.
#include "examples/catalogue.hpp"

#include "examples/divider.hpp"
#include "examples/fifo.hpp"
#include "examples/mac.hpp"
#include "examples/uart_tx.hpp"

namespace tailor::examples {

namespace {
template <int W, int D>
struct fifo_of {
  template <class Dom>
  using type = fifo<W, D, Dom>;
};
template <int W, int N>
struct divider_of {
  template <class Dom>
  using type = divider<W, N, Dom>;
};
}  // namespace

void register_blocks(hls::registry& r) {
  r.add({"uart_tx",
         "8N1 UART transmitter: a finite-state machine with a valid/ready byte input",
         "examples/uart_tx.hpp",
         {{"cycles_per_bit", "clock cycles per bit on the line", 4, {}, 2, 65535}},
         [](const hls::param_values& p) { return hls::trace<uart_tx>(static_cast<int>(p.at("cycles_per_bit"))); },
         {{{"cycles_per_bit", 4}}}});
  r.add({"fifo",
         "FIFO on block RAM, first word fall-through, valid/ready on both sides",
         "examples/fifo.hpp",
         {{"width", "bits per word", 16, {8, 16, 32}}, {"depth", "words in the RAM", 512, {16, 256, 512}}},
         [](const hls::param_values& p) {
           return hls::dispatch<8, 16, 32>(p.at("width"), [&]<long long W>() {
             return hls::dispatch<16, 256, 512>(p.at("depth"), [&]<long long N>() {
               return hls::trace<fifo_of<static_cast<int>(W), static_cast<int>(N)>::template type>();
             });
           });
         },
         {{{"width", 16}, {"depth", 512}}}});
  r.add({"mac16",
         "pipelined 16x16 signed multiply-accumulate into 32 bits (one SB_MAC16)",
         "examples/mac.hpp",
         {},
         [](const hls::param_values&) { return hls::trace<mac>(); },
         {{}}});
  r.add({"divider",
         "restoring unsigned divider, unrolled into N pipeline stages, one result per cycle",
         "examples/divider.hpp",
         {{"width", "bits of dividend, divisor, quotient and remainder", 16, {8, 16, 32}},
          {"stages", "pipeline stages N (latency); at most width", 4, {1, 2, 4, 8, 16}}},
         [](const hls::param_values& p) {
           return hls::dispatch<8, 16, 32>(p.at("width"), [&]<long long W>() {
             return hls::dispatch<1, 2, 4, 8, 16>(p.at("stages"), [&]<long long N>() {
               if constexpr (N <= W) {
                 return hls::trace<divider_of<static_cast<int>(W), static_cast<int>(N)>::template type>();
               } else {
                 throw hls::registry_error("divider: stages must not exceed width");
                 return hls::net::design{};
               }
             });
           });
         },
         {{{"width", 16}, {"stages", 4}}, {{"width", 8}, {"stages", 8}}}});
}

}  // namespace tailor::examples
