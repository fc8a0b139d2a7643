// A request to one of the board's four 32-bit banks in a cycle: what the command fetch and
// the fill put on a bank's port (docs/banks.md).
#pragma once

#include "hls/hls.hpp"

namespace tailor::raster {

inline constexpr int bank_count = 4;

template <class D>
struct bank_request {
  hls::uint<19, D> addr;
  hls::uint<32, D> wdata;
  hls::uint<4, D> byte_enable;
  hls::uint<1, D> write;
  hls::uint<1, D> read;
  HLS_FIELDS(addr, wdata, byte_enable, write, read)
};

}  // namespace tailor::raster
