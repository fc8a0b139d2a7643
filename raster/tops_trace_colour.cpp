// The colour tops' netlists (raster/tops.hpp), traced at the catalogue's optimisation: a trace runs once.
#include "hls/trace.hpp"
#include "raster/colour_top.hpp"
#include "raster/tops.hpp"

namespace tailor::raster {

template <class C>
hls::net::design trace_colour_top() {
  return hls::trace<colour_top_of<C>::template type>();
}

template hls::net::design trace_colour_top<gv_config>();
template hls::net::design trace_colour_top<gv32_config>();

}  // namespace tailor::raster
