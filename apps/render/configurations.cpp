// The configurations registered with tailor-render: one entry each.
#include "apps/render/configurations.hpp"

#include "apps/gv/gv_main.hpp"
#include "apps/ir/ir_main.hpp"
#include "raster/config.hpp"

namespace tailor::render {

const std::vector<registered_configuration>& configurations() {
  static const std::vector<registered_configuration> list = {
      {raster::ir_config::name, host::pipeline_kind::ir,
       "infrared simulation: 128x128 grey14, span buffer, heat and depth cue, 6-lane fill", "tailor-ir", &ir::ir_main},
      {raster::gv_config::name, host::pipeline_kind::gv,
       "geometric visualisation: 512x384 RGB555, depth buffer, Gouraud, perspective bilinear texture", "tailor-gv", &gv::gv_main},
      {raster::gv32_config::name, host::pipeline_kind::gv,
       "geometric visualisation at 8 bits a channel: 512x384 RGBA8888, 24-bit depth buffer, RGBA8888 texels", "", &gv::gv32_main},
  };
  return list;
}

}  // namespace tailor::render
