// A request to one of the board's four 32-bit banks in a cycle: what the command fetch and
// the fill put on a bank's port (docs/banks.md).
#pragma once

#include "hls/hls.hpp"
#include "raster/config.hpp"

namespace tailor::raster {

template <class D>
struct bank_request {
  hls::uint<bank_address_bits, D> addr;
  hls::uint<32, D> wdata;
  hls::uint<4, D> byte_enable;
  hls::uint<1, D> write;
  hls::uint<1, D> read;
  HLS_FIELDS(addr, wdata, byte_enable, write, read)
};

}  // namespace tailor::raster
