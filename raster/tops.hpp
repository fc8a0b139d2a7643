// The shipped rasteriser tops, compiled once: each top's netlist (hls::trace) and its cycle
// model are made in raster/tops_*.cpp, so that the programs and tests that run a top (the GL
// links, the main programs, the co-simulations) call these instead of compiling it again.
#pragma once

#include <memory>

#include "hls/block.hpp"
#include "hls/netlist.hpp"
#include "raster/config.hpp"

namespace tailor::raster {

// The colour top (raster/colour_top.hpp) of a colour configuration: gv, gv32.
template <class C>
hls::net::design trace_colour_top();
template <class C>
std::unique_ptr<hls::block_base> make_colour_top_model();

// The span-buffer top (raster/top.hpp) of ir, with parallel or serial setup.
template <class C, bool Serial>
hls::net::design trace_raster_top();
template <class C, bool Serial>
std::unique_ptr<hls::block_base> make_raster_top_model();

}  // namespace tailor::raster
