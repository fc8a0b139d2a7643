// Collects the block catalogues of every part of the project.
#include "tools/catalogue.hpp"

#include "board/catalogue.hpp"
#include "examples/catalogue.hpp"
#include "raster/catalogue.hpp"

namespace tailor {

void register_all_blocks(hls::registry& r) {
  examples::register_blocks(r);
  raster::register_blocks(r);
  board::register_blocks(r);
  register_shading_units(r);
}

}  // namespace tailor
