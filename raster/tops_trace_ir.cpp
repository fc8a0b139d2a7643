// The span-buffer tops' netlists (raster/tops.hpp), traced at the catalogue's optimisation: a trace runs once.
#include "hls/trace.hpp"
#include "raster/top.hpp"
#include "raster/tops.hpp"

namespace tailor::raster {

namespace {
template <class C, bool Serial>
struct raster_top_of {
  template <class D>
  using type = raster_top<C, Serial, D>;
};
}  // namespace

template <class C, bool Serial>
hls::net::design trace_raster_top() {
  return hls::trace<raster_top_of<C, Serial>::template type>();
}

template hls::net::design trace_raster_top<ir_config, false>();
template hls::net::design trace_raster_top<ir_config, true>();

}  // namespace tailor::raster
