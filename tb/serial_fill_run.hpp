// Runs the serial fill unit's cycle model (the value domain) over a frame's command lists,
// with a model of the board's command buffer: the frame it writes and the cycles it takes.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/fill_commands.hpp"
#include "raster/serial_fill_unit.hpp"

namespace tailor::tb {

struct serial_fill_result {
  std::vector<std::uint16_t> frame;  // row-major 128 x 128
  std::vector<int> writes;           // per pixel: how many times it was written
  std::uint64_t cycles = 0;          // from each start to its done, summed over the lists
  std::uint64_t pixels = 0;          // the unit's own count
};

inline serial_fill_result run_serial_fill(const std::vector<host::fill_batch>& batches, std::uint64_t cycle_limit = 50'000'000) {
  using C = raster::ir_config;
  using V = hls::value_domain;
  raster::serial_fill<C, V> unit;
  serial_fill_result r;
  r.frame.assign(static_cast<std::size_t>(C::width) * C::height, 0);
  r.writes.assign(r.frame.size(), 0);
  unit.commit(true);
  for (const auto& batch : batches) {
    std::vector<std::uint16_t> memory(raster::serial_fill_layout<C>::memory_words, 0);
    std::copy(batch.words.begin(), batch.words.end(), memory.begin());
    std::uint16_t rdata = 0;
    bool started = false;
    for (std::uint64_t n = 0;; ++n) {
      if (n > cycle_limit) throw std::runtime_error("serial fill: no done after " + std::to_string(cycle_limit) + " cycles");
      unit.start = hls::uint<1>(started ? 0 : 1);
      unit.mem_rdata = hls::uint<16>(rdata);
      unit.tick();
      if (unit.mem_read.to_uint64()) rdata = memory.at(unit.mem_addr.to_uint64());
      if (unit.frame_write.to_uint64()) {
        const auto a = unit.frame_addr.to_uint64();
        r.frame.at(a) = static_cast<std::uint16_t>(unit.frame_data.to_uint64());
        ++r.writes.at(a);
      }
      const bool done = unit.done.to_uint64() != 0;
      r.pixels = unit.pixels.to_uint64();
      unit.commit();
      started = true;
      if (done) {
        r.cycles += n;
        break;
      }
    }
  }
  return r;
}

}  // namespace tailor::tb
