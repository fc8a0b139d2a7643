// The board blocks as the generator lists them; the iCEBreaker build's core is shipped.
#include "board/catalogue.hpp"

#include "board/display_board.hpp"
#include "board/link_protocol.hpp"

namespace tailor::board {

void register_blocks(hls::registry& r) {
  r.add({"uart_rx",
         "8N1 UART receiver: two-flop synchroniser, mid-bit sampling, framing errors counted",
         "board/uart_rx.hpp",
         {{"cycles_per_bit", "clock cycles per bit on the line", 25, {}, 4, 65535}},
         [](const hls::param_values& p) { return hls::trace<uart_rx>(static_cast<int>(p.at("cycles_per_bit"))); },
         {}});
  r.add({"sensor_stage",
         "sensor stage: a 128x128 frame through blur, noise and quantisation, a pixel every 11 cycles",
         "board/sensor_stage.hpp",
         {},
         [](const hls::param_values&) { return hls::trace<sensor_stage>(); },
         {}});
  r.add({"video_out",
         "640x480 video out: the front frame buffer scaled up to 480x480, swapped at vertical blank",
         "board/video_out.hpp",
         {},
         [](const hls::param_values&) { return hls::trace<video_out>(); },
         {}});
  r.add({"display_board",
         "iCEBreaker board core: UART link, double-buffered SPRAM frame, 640x480 video scaled up",
         "board/display_board.hpp",
         {{"cycles_per_bit", "clock cycles per bit of the UART link", link_command::shipped_cycles_per_bit, {}, 4, 65535}},
         [](const hls::param_values& p) {
           return hls::trace<display_board>(static_cast<int>(p.at("cycles_per_bit")));
         },
         {{{"cycles_per_bit", link_command::shipped_cycles_per_bit}}}});
}

}  // namespace tailor::board
