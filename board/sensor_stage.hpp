// The board's sensor stage: a frame from the upload buffer through the infrared sensor
// (raster/sensor.hpp, the C-sim's own datapath) into the back buffer, a pixel every 11 cycles.
#pragma once

#include <array>
#include <string>

#include "board/link_protocol.hpp"
#include "board/video_mode.hpp"
#include "raster/config.hpp"
#include "raster/sensor.hpp"

namespace tailor::board {

using namespace hls::literals;

template <class D>
struct sensor_stage : hls::block<D> {
  HLS_BLOCK_TYPES(D);
  using pixel_addr = uint<video_mode::pixel_addr_bits>;
  static constexpr int side = video_mode::frame_side;
  static constexpr int steps = link_command::sensor_cycles_per_pixel;

  hls::in<bit> configure{this, "configure"};  // take seed, frame_number and sensor_on
  hls::in<uint<32>> seed{this, "seed"};
  hls::in<uint<16>> frame_number{this, "frame_number"};
  hls::in<bit> sensor_on{this, "sensor_on"};  // 0: copy the frame as it is
  hls::in<bit> start{this, "start"};          // from pixel (0, 0)
  hls::in<bit> active{this, "active"};        // the link lets the stage run
  hls::in<uint<16>> upload_q{this, "upload_q"};  // the upload buffer's word read last cycle
  hls::out<bit> read{this, "read"};                    // read the upload buffer at read_address
  hls::out<pixel_addr> read_address{this, "read_address"};
  hls::out<bit> write{this, "write"};                  // write write_pixel to the back buffer
  hls::out<pixel_addr> write_address{this, "write_address"};
  hls::out<uint<16>> write_pixel{this, "write_pixel"};
  hls::out<bit> done{this, "done"};  // the last pixel has left the pipeline

  // Pixel (px, py), the neighbour being read, the 3x3 window, the parameters.
  hls::reg<uint<7>> px{this, "px", 0_c};
  hls::reg<uint<7>> py{this, "py", 0_c};
  hls::reg<uint<4>> step{this, "step", 0_c};
  hls::reg<std::array<raster::counts<raster::ir_config, D>, 9>> window{this, "window"};
  hls::reg<bit> finishing{this, "finishing", 0_c};  // the last pixel is in the sensor pipeline
  hls::pipeline<D> sensing{this, "sensing", 3};
  hls::reg<uint<32>> frame_seed{this, "frame_seed", 0_c};
  hls::reg<uint<16>> frame{this, "frame", 0_c};
  hls::reg<bit> noisy{this, "noisy", 0_c};
  hls::reg<bit> out_go{this, "out_go", 0_c};  // a processed pixel for the back buffer, this cycle
  hls::reg<pixel_addr> out_address{this, "out_address", 0_c};
  hls::reg<uint<16>> out_pixel{this, "out_pixel", 0_c};

  std::string module_name() const override { return "sensor_stage"; }
  std::string source_header() const override { return "board/sensor_stage.hpp"; }
  std::string purpose() const override {
    return "sensor stage: a 128x128 frame through blur, noise and quantisation (or copied), a pixel at a time";
  }
  std::string timing() const override {
    return "a pixel every " + std::to_string(steps) +
           " cycles: nine neighbour reads, the last read's data, the pipeline entry; 3 pipeline stages to the write";
  }

 protected:
  void behaviour() override {
    hls::when(configure, [&] {
      frame_seed.next = seed;
      frame.next = frame_number;
      noisy.next = sensor_on;
    });
    // The datapath, pipelined: the noise hash, then raster::sensor_pixel with its own cut
    // points. A pixel enters when its window is complete.
    const bit window_complete = hls::name(active & (step == hls::constant<steps - 1>{}), "window_complete");
    const auto& win = static_cast<const std::array<raster::counts<raster::ir_config, D>, 9>&>(window);
    const auto sensed = sensing.run(window_complete, 1_c, [&](auto& p) {
      const auto h = hls::name(raster::sensor_hash<D>(frame_seed, frame, px, py), "hash");
      p.stage();
      const auto noisy_pixel = raster::sensor_pixel<raster::ir_config>(win, h, [&] { p.stage(); });
      return hls::select(noisy, noisy_pixel, win[4]);
    });
    out_go.next = sensed.valid;
    out_pixel.next = sensed.data;
    bit finished = 0_c;
    hls::when(active, [&] {
      // The 3x3 neighbours, read from the upload buffer a step each.
      std::array<raster::counts<raster::ir_config, D>, 9> w = window;
      for (int k = 1; k <= 9; ++k) {
        hls::when(step == uint<4>(k), [&] { w[static_cast<std::size_t>(k - 1)] = hls::bits<13, 0>(upload_q); });
      }
      window.next = w;
      step.next = hls::wrap<uint<4>>(step + 1_c);
      hls::when(step == hls::constant<steps - 1>{}, [&] {
        step.next = 0_c;
        out_address.next = hls::cat(py, px);
        px.next = hls::wrap<uint<7>>(px + 1_c);
        hls::when(px == hls::constant<side - 1>{}, [&] { py.next = hls::wrap<uint<7>>(py + 1_c); });
        hls::when((px == hls::constant<side - 1>{}) & (py == hls::constant<side - 1>{}), [&] { finishing.next = 1_c; });
      });
      hls::when(finishing & sensed.valid, [&] {
        finishing.next = 0_c;
        finished = 1_c;
      });
    });
    hls::when(start, [&] {
      px.next = 0_c;
      py.next = 0_c;
      step.next = 0_c;
    });

    // The neighbour of this step (edges repeat the border), read for the next.
    const auto xs = hls::name(raster::sensor_neighbours<side, uint<7>>(px), "neighbour_x");
    const auto ys = hls::name(raster::sensor_neighbours<side, uint<7>>(py), "neighbour_y");
    uint<7> nx = px, ny = py;
    for (int k = 0; k < 9; ++k) {
      hls::when(step == uint<4>(k), [&] {
        nx = xs[static_cast<std::size_t>(k % 3)];
        ny = ys[static_cast<std::size_t>(k / 3)];
      });
    }
    read = active & (step < 9_c);
    read_address = hls::cat(hls::name(ny, "next_y"), hls::name(nx, "next_x"));
    write = out_go;
    write_address = out_address;
    write_pixel = out_pixel;
    done = finished;
  }
};

}  // namespace tailor::board
