// tailor-gen-test: the generator over the project's blocks plus the tests' own blocks.
#include "gen/main.hpp"
#include "raster/depth_unit.hpp"
#include "raster/pixel_packer_unit.hpp"
#include "tests/support/op_zoo.hpp"
#include "tests/support/small_blocks.hpp"
#include "tools/catalogue.hpp"

namespace {

template <int W1, bool S1, int W2, bool S2>
struct zoo {
  template <class D>
  using type = tailor::test::op_zoo<W1, S1, W2, S2, D>;
};

template <int W1, bool S1, int W2, bool S2>
void add_zoo(hls::registry& r, const std::string& name) {
  r.add({name, "every operator on two operands (test block)", "tests/support/op_zoo.hpp", {},
         [](const hls::param_values&) { return hls::trace<zoo<W1, S1, W2, S2>::template type>(); }, {}});
}

template <template <class> class B>
void add_small(hls::registry& r, const std::string& name) {
  r.add({name, "small block (test)", "tests/support/small_blocks.hpp", {},
         [](const hls::param_values&) { return hls::trace<B>(); }, {}});
}

// The geometric-visualisation units at sizes a co-simulation covers: a 64-word depth buffer
// wraps its tags and clears for real within a few thousand cycles.
template <class D>
using depth_d16_w64 = tailor::raster::depth_unit<tailor::raster::depth_buffer<tailor::raster::depth16, 64>, D>;
template <class D>
using depth_d24_w64 = tailor::raster::depth_unit<tailor::raster::depth_buffer<tailor::raster::depth24, 64>, D>;
template <class D>
using packer_rgba8888_n2 = tailor::raster::pixel_packer<tailor::raster::packer_shape<tailor::raster::rgba8888, 2, 20, 8>, D>;
template <class D>
using packer_grey14_n6 = tailor::raster::pixel_packer<tailor::raster::packer_shape<tailor::raster::grey14, 6, 24, 9>, D>;

template <template <class> class B>
void add_gv(hls::registry& r, const std::string& name, const char* header) {
  r.add({name, "geometric-visualisation unit at a test size", header, {},
         [](const hls::param_values&) { return hls::trace<B>(); }, {}});
}

}  // namespace

int main(int argc, char** argv) {
  hls::registry r;
  tailor::register_all_blocks(r);
  add_zoo<7, true, 9, false>(r, "zoo_s7_u9");
  add_zoo<1, false, 3, true>(r, "zoo_u1_s3");
  add_zoo<33, true, 31, true>(r, "zoo_s33_s31");
  add_zoo<64, false, 64, false>(r, "zoo_u64_u64");
  add_zoo<65, true, 40, false>(r, "zoo_s65_u40");
  add_zoo<100, false, 127, true>(r, "zoo_u100_s127");
  add_small<tailor::test::counter>(r, "counter");
  add_small<tailor::test::chooser>(r, "chooser");
  add_small<tailor::test::scaler>(r, "scaler");
  add_small<tailor::test::memories>(r, "memories");
  add_small<tailor::test::counter_pair>(r, "counter_pair");
  add_small<tailor::test::two_slices>(r, "two_slices");
  add_small<tailor::test::chained_pipelines>(r, "chained_pipelines");
  add_small<tailor::test::keyword_names>(r, "keyword_names");
  add_gv<depth_d16_w64>(r, "depth_unit_d16_w64", "raster/depth_unit.hpp");
  add_gv<depth_d24_w64>(r, "depth_unit_d24_w64", "raster/depth_unit.hpp");
  add_gv<packer_rgba8888_n2>(r, "pixel_packer_rgba8888_n2", "raster/pixel_packer_unit.hpp");
  add_gv<packer_grey14_n6>(r, "pixel_packer_grey14_n6", "raster/pixel_packer_unit.hpp");
  return tailor::gen::main(argc, argv, r, {.name = "tailor-gen-test", .about = "tailor-gen with the tests' own blocks"});
}
