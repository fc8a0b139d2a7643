// Makes a configuration with a shading unit of its own known to the generator: the unit, the fill with it, the rasteriser's top.
#pragma once

#include <string>

#include "hls/registry.hpp"
#include "raster/shading_unit_block.hpp"
#include "raster/top.hpp"

namespace tailor::raster {

// The fill and the top of a configuration as templates of the domain alone.
template <class C>
struct shaded_blocks_of {
  template <class D>
  using fill = span_filler<C, D>;
  template <class D>
  using top = raster_top<C, false, D>;
};

// The blocks of configuration C (an infrared configuration whose C::shader is a unit of its
// own), named after it: `shading_unit_<name>` (the unit alone; its source is `header`, the
// unit's file), `span_filler_<name>` and `raster_<name>` (the top with the parallel setup).
// None is shipped in rtl/, so that a plug-in changes nothing in the tree but its own file and
// its registration (tailor_shading_unit() in CMake, which writes this call).
template <class C>
void register_shading_unit(hls::registry& r, const std::string& header) {
  using S = typename C::shader;
  const std::string name = C::name;
  r.add({"shading_unit_" + name,
         "shading unit " + S::name() + " of " + name + ": " + std::to_string(S::count_bits) + "-bit counts to " +
             C::pixel_format::name() + " pixels",
         header, {}, [](const hls::param_values&) { return hls::trace<shading_unit_of<S>::template block>(); }, {}});
  r.add({"span_filler_" + name,
         std::to_string(C::lanes) + "-lane span fill of " + name + ", its counts through the shading unit " + S::name(),
         "raster/fill_unit.hpp", {},
         [](const hls::param_values&) { return hls::trace<shaded_blocks_of<C>::template fill>(); }, {}});
  r.add({"raster_" + name, "infrared rasteriser of " + name + ": parallel setup, span buffer, the fill with " + S::name() + " (top)",
         "raster/top.hpp", {}, [](const hls::param_values&) { return hls::trace<shaded_blocks_of<C>::template top>(); },
         {}});
}

}  // namespace tailor::raster
