// The fixed-point triangle that enters setup, and the record that setup makes of it.
#pragma once

#include <array>
#include <type_traits>

#include "hls/hls.hpp"
#include "raster/attributes.hpp"
#include "raster/texel.hpp"

namespace tailor::raster {

// Attributes interpolated in screen space, in one common signed width for the datapath
// (attribute_width), in the order and with the names of the configuration's attribute set.
template <class C, class D>
struct tri_vertex {
  hls::sint<C::coord_bits, D> x, y;  // sub-pixels (y down); pixel centres at +1/2
  std::array<hls::sint<attribute_width, D>, attributes<C>::count> a;
  HLS_FIELDS(x, y, a)
};

// How a triangle is shaded besides its planes: its texture and its heat source. Setup passes
// it on unchanged, and every record the fill reads holds it. It comes last in each struct
// that holds it: the bank and command-buffer words (packing.hpp) keep the order of the leaves.
template <class C, class D>
struct infrared_shading {
  hls::uint<1, D> textured;
  hls::uint<4, D> tex_log2_width, tex_log2_height;  // texture sides are 1 << log2 (at most 256)
  hls::uint<20, D> tex_base;                        // first word of the texture in its bank
  counts<C, D> heat;                                // heat amplitude where r = 0
  HLS_FIELDS(textured, tex_log2_width, tex_log2_height, tex_base, heat)
};

// Gouraud colour: whether the triangle is textured, and its texture in the texture bank.
template <class C, class D>
struct colour_shading {
  hls::uint<1, D> textured;
  texture_descriptor<D> texture;
  HLS_FIELDS(textured, texture)
};

template <class C, class D>
using triangle_shading = std::conditional_t<attributes<C>::infrared, infrared_shading<C, D>, colour_shading<C, D>>;

template <class C, class D>
struct input_triangle {
  tri_vertex<C, D> v0, v1, v2;  // counter-clockwise on screen
  triangle_shading<C, D> shading;
  HLS_FIELDS(v0, v1, v2, shading)
};

// An attribute's value at a pixel, and its gradient per pixel: F fraction bits below the
// attribute's own unit (which is the attribute's, not the type's: docs/raster.md, "Formats").
template <class C, class D = hls::value_domain>
using attribute_value = hls::sfixed<formats<C>::plane, formats<C>::plane - formats<C>::F, D>;
template <class C, class D = hls::value_domain>
using attribute_gradient = hls::sfixed<formats<C>::gradient, formats<C>::gradient - formats<C>::F, D>;

// a(x, y) = a + dx * x + dy * y at the centre of pixel (x, y).
template <class C, class D>
struct plane_eq {
  attribute_value<C, D> a;
  attribute_gradient<C, D> dx, dy;
  HLS_FIELDS(a, dx, dy)
};

// An edge's x in pixels and its step per line: the sub-pixels' S fraction bits and 16 more.
template <class C, class D = hls::value_domain>
using edge_position = hls::sfixed<formats<C>::edge_x, formats<C>::edge_x - formats<C>::S - formats<C>::edge_frac, D>;
template <class C, class D = hls::value_domain>
using edge_step = hls::sfixed<formats<C>::slope, formats<C>::slope - formats<C>::S - formats<C>::edge_frac, D>;

// An edge stepped line by line: x at the centre of `line`, and the step per line.
template <class C, class D>
struct edge_walk {
  edge_position<C, D> x;
  edge_step<C, D> step;
  HLS_FIELDS(x, step)
};

template <class C, class D>
struct triangle_record {
  hls::uint<1, D> valid;  // positive area and at least one line on screen
  hls::sint<formats<C>::record_line, D> first_line, mid_line, end_line;  // lines [first, end) on screen; the short side switches at mid
  hls::uint<1, D> long_is_left;
  edge_walk<C, D> long_edge, upper_edge, lower_edge;  // at first_line, first_line and mid_line
  std::array<plane_eq<C, D>, attributes<C>::count> planes;
  triangle_shading<C, D> shading;
  HLS_FIELDS(valid, first_line, mid_line, end_line, long_is_left, long_edge, upper_edge, lower_edge, planes, shading)
};

}  // namespace tailor::raster
