// The span-buffer tops' cycle models (raster/tops.hpp), at the build type's optimisation: they run every cycle.
#include "raster/top.hpp"
#include "raster/tops.hpp"

namespace tailor::raster {

template <class C, bool Serial>
std::unique_ptr<hls::block_base> make_raster_top_model() {
  return std::make_unique<raster_top<C, Serial, hls::value_domain>>();
}

template std::unique_ptr<hls::block_base> make_raster_top_model<ir_config, false>();
template std::unique_ptr<hls::block_base> make_raster_top_model<ir_config, true>();

}  // namespace tailor::raster
