// The board's video out: 640x480 timing, the front buffer's pixel under the raster (the
// 128x128 frame scaled up to the centred 480x480 window), and the buffer swap at vertical
// blank.
#pragma once

#include <array>
#include <string>

#include "board/video_mode.hpp"
#include "hls/hls.hpp"

namespace tailor::board {

using namespace hls::literals;

template <class D>
struct video_out : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using pixel_addr = uint<video_mode::pixel_addr_bits>;

  hls::in<std::array<uint<16>, 2>> buffer_q{this, "buffer_q"};  // each frame buffer's word read last cycle
  hls::in<bit> swap{this, "swap"};  // show the back buffer from the next vertical blank
  hls::out<bit> reads{this, "reads"};                // the front buffer reads `source` this cycle
  hls::out<pixel_addr> source{this, "source"};       // the source pixel under the raster
  hls::out<bit> front_buffer{this, "front_buffer"};  // the buffer shown
  hls::out<bit> swap_pending{this, "swap_pending"};
  hls::out<uint<16>> frames_shown{this, "frames_shown"};
  hls::out<bit> de{this, "de"};
  hls::out<bit> hsync_n{this, "hsync_n"};
  hls::out<bit> vsync_n{this, "vsync_n"};
  hls::out<uint<4>> grey{this, "grey"};

  hls::reg<uint<10>> h{this, "h", 0_c};
  hls::reg<uint<10>> v{this, "v", 0_c};
  hls::reg<uint<7>> column{this, "column", 0_c};  // source pixel under (h, v), with remainders
  hls::reg<uint<9>> column_rem{this, "column_rem", 0_c};
  hls::reg<uint<7>> row{this, "row", 0_c};
  hls::reg<uint<9>> row_rem{this, "row_rem", 0_c};
  hls::reg<bit> stepping_columns{this, "stepping_columns", 0_c};  // h in [80, 559): the column steps
  hls::reg<bit> window_columns{this, "window_columns", 0_c};      // h in [80, 560)
  hls::reg<bit> window_lines{this, "window_lines", 1_c};          // v in [0, 480)
  hls::reg<bit> read_stage{this, "read_stage", 0_c};  // the first stage: a source pixel was read
  hls::reg<bit> de_stage{this, "de_stage", 0_c};
  hls::reg<bit> hsync_stage{this, "hsync_stage", 1_c};
  hls::reg<bit> vsync_stage{this, "vsync_stage", 1_c};
  hls::reg<bit> de_out{this, "de_out", 0_c};
  hls::reg<bit> hsync_out{this, "hsync_out", 1_c};
  hls::reg<bit> vsync_out{this, "vsync_out", 1_c};
  hls::reg<uint<4>> grey_out{this, "grey_out", 0_c};
  hls::reg<bit> front{this, "front", 0_c};
  hls::reg<bit> pending{this, "pending", 0_c};
  hls::reg<uint<16>> shown{this, "shown", 0_c};

  std::string module_name() const override { return "video_out"; }
  std::string source_header() const override { return "board/video_out.hpp"; }
  std::string purpose() const override {
    return "640x480 video out: the front frame buffer scaled up to 480x480, the buffers swapped at vertical blank";
  }
  std::string timing() const override {
    return "a pixel a cycle; the outputs are 2 cycles behind the raster counters (the source pixel's read, then the "
           "outputs)";
  }

 protected:
  void behaviour() override {
    using M = video_mode;
    // Two stages: read the source pixel, then the outputs.
    const auto& q = static_cast<const std::array<uint<16>, 2>&>(buffer_q);
    const auto& front_q = hls::select(front, q[1], q[0]);
    const bit video_reads = window_columns & window_lines;
    read_stage.next = video_reads;
    de_stage.next = (h < hls::constant<M::width>{}) & (v < hls::constant<M::height>{});
    hsync_stage.next = !((h >= hls::constant<M::h_sync_start>{}) & (h < hls::constant<M::h_sync_end>{}));
    vsync_stage.next = !((v >= hls::constant<M::v_sync_start>{}) & (v < hls::constant<M::v_sync_end>{}));
    de_out.next = de_stage;
    hsync_out.next = hsync_stage;
    vsync_out.next = vsync_stage;
    grey_out.next = hls::select(read_stage, hls::bits<13, 10>(front_q), hls::uint<4, D>(0_c));
    advance();
    // A swap asked for in the cycle that vertical blank begins waits for the next one.
    hls::when(swap, [&] { pending.next = 1_c; });

    reads = video_reads;
    source = hls::cat(row, column);
    front_buffer = front;
    swap_pending = pending;
    frames_shown = shown;
    de = de_out;
    hsync_n = hsync_out;
    vsync_n = vsync_out;
    grey = grey_out;
  }

 private:
  // One pixel clock: h, v and the source pixel under them (col * 480 + rem = (x - 80) * 128).
  // The tests are on h and v, not on h + 1 and v + 1, to keep the adders off the enables.
  void advance() {
    using M = video_mode;
    const bit end_of_line = h == hls::constant<M::h_total - 1>{};
    const auto column_step = column_rem + hls::constant<M::frame_side>{};
    const bit column_carry = column_step >= hls::constant<M::window>{};
    hls::when(end_of_line, [&] { h.next = 0_c; }).otherwise([&] { h.next = hls::wrap<uint<10>>(h + 1_c); });
    // Window flags, set and cleared by equalities (no magnitude comparators on the path).
    const bit at_left = h == hls::constant<M::left - 1>{};
    hls::when(at_left, [&] {
      stepping_columns.next = 1_c;
      window_columns.next = 1_c;
    });
    hls::when(h == hls::constant<M::left + M::window - 2>{}, [&] { stepping_columns.next = 0_c; });
    hls::when(h == hls::constant<M::left + M::window - 1>{}, [&] { window_columns.next = 0_c; });
    hls::when(at_left, [&] {
      column.next = 0_c;
      column_rem.next = 0_c;
    }).elsewhen(stepping_columns, [&] {
      column_rem.next = hls::wrap<uint<9>>(hls::select(column_carry, column_step - hls::constant<M::window>{}, column_step));
      column.next = hls::wrap<uint<7>>(column + column_carry);
    });
    hls::when(end_of_line, [&] {
      const bit end_of_frame = v == hls::constant<M::v_total - 1>{};
      const auto row_step = row_rem + hls::constant<M::frame_side>{};
      const bit row_carry = row_step >= hls::constant<M::window>{};
      const bit last_window_line = v == hls::constant<M::window - 1>{};
      hls::when(last_window_line, [&] { window_lines.next = 0_c; });
      hls::when(end_of_frame, [&] {
        v.next = 0_c;
        row.next = 0_c;
        row_rem.next = 0_c;
        window_lines.next = 1_c;
      }).otherwise([&] {
        v.next = hls::wrap<uint<10>>(v + 1_c);
        hls::when(window_lines & !last_window_line, [&] {
          row_rem.next = hls::wrap<uint<9>>(hls::select(row_carry, row_step - hls::constant<M::window>{}, row_step));
          row.next = hls::wrap<uint<7>>(row + row_carry);
        });
      });
      // Vertical blank begins: the only moment the front buffer may change.
      hls::when(last_window_line & pending, [&] {
        front.next = !front;
        pending.next = 0_c;
        shown.next = hls::wrap<uint<16>>(shown + 1_c);
      });
    });
  }
};

}  // namespace tailor::board
