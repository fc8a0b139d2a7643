// The C-sim frame of a scene.
#include "host/render_frame.hpp"

#include "host/geometry.hpp"
#include "host/to_fixed.hpp"
#include "raster/csim.hpp"

namespace tailor::host {

std::vector<std::uint16_t> render_frame(const scene& s, int frame) {
  const auto geometry = project_frame(s, frame);
  quantise_stats q;
  const auto job = to_fixed(s, geometry, place_textures(s), q);
  raster::csim<raster::ir_config> sim;
  std::vector<std::uint16_t> pixels;
  sim.render(job, pixels);
  return pixels;
}

}  // namespace tailor::host
