// The rasteriser blocks as the generator lists them; the infrared configuration is shipped,
// and so is the geometric visualisation's perspective divider.
#include "raster/catalogue.hpp"

#include "raster/perspective_divider.hpp"
#include "raster/depth_unit.hpp"
#include "raster/pixel_packer_unit.hpp"
#include "raster/serial_fill_unit.hpp"
#include "raster/texture_sampler.hpp"
#include "raster/top.hpp"
#include "raster/tops.hpp"

namespace tailor::raster {

namespace {
template <class D>
using setup_parallel_ir = setup_parallel<ir_config, D>;
template <class D>
using setup_serial_ir = setup_serial<ir_config, D>;
template <class D>
using walker_ir = span_walker<ir_config, D>;
template <class D>
using inserter_ir = span_inserter<ir_config, D>;
template <class D>
using filler_ir = span_filler<ir_config, D>;
template <class D>
using serial_fill_ir = serial_fill<ir_config, D>;
template <class D>
using setup_parallel_gv = setup_parallel<gv_config, D>;
template <class D>
using setup_serial_gv = setup_serial<gv_config, D>;
template <class D>
using walker_gv = span_walker<gv_config, D>;
template <class D>
using fetch_ir = command_fetch<ir_config, D>;
template <class D>
using counters_ir = raster_counters<ir_config, D>;
template <class D>
using span_fifo_ir = hls::reg_fifo<span<ir_config, D>, 4, D>;

// The geometric-visualisation units: 512x384, RGB555, 16 fraction bits, a depth buffer.
template <class D>
using pixel_packer_rgb555 = pixel_packer<packer_shape<rgb555, 2, 24, 16>, D>;
template <class D>
using depth_unit_d16 = depth_unit<gv_depth_buffer<depth16>, D>;
template <class D>
using depth_unit_d24 = depth_unit<gv_depth_buffer<depth24>, D>;
// Geometric visualisation's sampler: RGB555, S10.8 texel coordinates, 128 sets of 8-texel lines
// a quadrant (4 KB of texels); and a small RGBA8888 one whose cache misses often (tests).
template <class D>
using texture_sampler_gv = texture_sampler<texel_format::rgb555, 10, 8, 7, 3, D>;
template <class D>
using texture_sampler_small_rgba = texture_sampler<texel_format::rgba8888, 10, 8, 2, 2, D>;

// A top, traced where it is compiled once (raster/tops.hpp). The sanitizer configuration
// defines TAILOR_CATALOGUE_WITHOUT_TOPS and lists no top: tracing the four at -O0 under ASan
// was a fifth of its build, for the generator fuzzer, whose inputs name parameterised blocks
// (the tops have no parameters; the release build traces and emits them).
hls::block_entry top_entry(const char* name, const char* help, const char* header, hls::net::design (*trace_top)()) {
  hls::block_entry e{name, help, header, {}, [trace_top](const hls::param_values&) { return trace_top(); }, {}};
  e.shipped.push_back({});
  return e;
}

template <template <class> class B>
hls::block_entry entry(const char* name, const char* help, bool shipped, const char* header = "raster/top.hpp") {
  hls::block_entry e{name, help, header, {}, [](const hls::param_values&) { return hls::trace<B>(); }, {}};
  if (shipped) e.shipped.push_back({});
  return e;
}
}  // namespace

void register_blocks(hls::registry& r) {
#ifndef TAILOR_CATALOGUE_WITHOUT_TOPS
  r.add(top_entry("raster_ir", "infrared rasteriser: parallel setup, span buffer, 6-lane fill (top)", "raster/top.hpp",
                  &trace_raster_top<ir_config, false>));
  r.add(top_entry("raster_ir_serial", "infrared rasteriser with the serial (one-multiplier) setup (top)", "raster/top.hpp",
                  &trace_raster_top<ir_config, true>));
#endif
  r.add(entry<setup_parallel_ir>("setup_parallel_ir", "polygon setup, pipelined: one triangle a cycle", false));
  r.add(entry<setup_serial_ir>("setup_serial_ir", "polygon setup, one micro-step a cycle through one multiplier", false));
  r.add(entry<walker_ir>("span_walker_ir", "span walker: a triangle's spans, one line a cycle", false));
  r.add(entry<inserter_ir>("span_inserter_ir", "span insertion unit: span databases of every Nth line", false));
  r.add(entry<filler_ir>("span_filler_ir", "6-lane span fill with texture, heat and depth cue", false));
  r.add(entry<serial_fill_ir>("serial_fill_ir", "serial span fill through one shared multiplier, from a 16-bit command buffer", false,
                                     "raster/serial_fill_unit.hpp"));
  r.add(entry<span_fifo_ir>("span_fifo_ir", "4-entry register FIFO of spans, ahead of each insertion unit", false));
  r.add(entry<fetch_ir>("command_fetch_ir", "command fetch: a list's items from the four banks, four words a cycle", false,
                        "raster/command_fetch.hpp"));
  // The geometric visualisation's setup and walk: the same source at its widths (512x384,
  // 16 fraction bits, six attributes).
  r.add(entry<setup_parallel_gv>("setup_parallel_gv", "polygon setup at the gv widths, pipelined: one triangle a cycle", false));
  r.add(entry<setup_serial_gv>("setup_serial_gv", "polygon setup at the gv widths through one 41-bit multiplier", false));
  r.add(entry<walker_gv>("span_walker_gv", "span walker at the gv widths: a triangle's spans, one line a cycle", false));
  r.add(entry<perspective_divider_gv>("perspective_divider_gv",
                                      "perspective divider of the geometric visualisation: u = s/q, v = t/q per pixel, pipelined", true,
                                      "raster/perspective_divider.hpp"));
  r.add(entry<counters_ir>("raster_counters_ir", "the rasteriser's counts and per-stage busy, stalled and idle cycles", false,
                           "raster/counters.hpp"));
  r.add(entry<pixel_packer_rgb555>("pixel_packer_rgb555", "two RGB555 pixels from interpolated colour to a bank word with byte enables",
                                   true, "raster/pixel_packer_unit.hpp"));
  r.add(entry<depth_unit_d16>("depth_unit_d16", "depth test, 16-bit depth two a word, frame tags on chip (512x384)", true,
                              "raster/depth_unit.hpp"));
  r.add(entry<depth_unit_d24>("depth_unit_d24", "depth test, 24-bit depth with an 8-bit frame tag a word (512x384)", true,
                              "raster/depth_unit.hpp"));
  r.add(entry<texture_sampler_gv>("texture_sampler_bilinear_rgb555",
                                  "nearest and bilinear RGB555 texture sampling through a 4 KB texel cache, a sample a cycle on hits",
                                  true, "raster/texture_sampler.hpp"));
#ifndef TAILOR_CATALOGUE_WITHOUT_TOPS
  r.add(top_entry("colour_raster_gv",
                  "geometric-visualisation rasteriser: triangle fetch, parallel setup, span walk, depth-tested "
                  "perspective-textured RGB555 fill (top)",
                  "raster/colour_top.hpp", &trace_colour_top<gv_config>));
  r.add(top_entry("colour_raster_gv32",
                  "geometric visualisation at 8 bits a channel: the colour rasteriser with RGBA8888 pixels and "
                  "texels and a 24-bit depth buffer (top)",
                  "raster/colour_top.hpp", &trace_colour_top<gv32_config>));
#endif
  r.add(entry<texture_sampler_small_rgba>("texture_sampler_small_rgba8888",
                                          "RGBA8888 texture sampling through a 4-set texel cache (test configuration)", false,
                                          "raster/texture_sampler.hpp"));
}

}  // namespace tailor::raster
