// The colour tops' cycle models (raster/tops.hpp), at the build type's optimisation: they run every cycle.
#include "raster/colour_top.hpp"
#include "raster/tops.hpp"

namespace tailor::raster {

template <class C>
std::unique_ptr<hls::block_base> make_colour_top_model() {
  return std::make_unique<colour_top<C, hls::value_domain>>();
}

template std::unique_ptr<hls::block_base> make_colour_top_model<gv_config>();
template std::unique_ptr<hls::block_base> make_colour_top_model<gv32_config>();

}  // namespace tailor::raster
