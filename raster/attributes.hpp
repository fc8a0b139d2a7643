// The attributes a configuration interpolates across a triangle, chosen by its shading and
// texture: their order, names and fraction-bit groups.
#pragma once

#include <array>

#include "raster/config.hpp"

namespace tailor::raster {

// The infrared model's attributes: q = near/w (uint, 24 fraction bits), base radiance
// (counts), u and v (texels, 8 fraction bits), and the heat offset r (12 fraction bits).
enum attribute : int { attr_q, attr_intensity, attr_u, attr_v, attr_rx, attr_ry, attr_rz, attribute_count };

// Gouraud colour: q = near/w first (depth, and the perspective divisor), the lit colour's
// channels, then u/w and v/w where the texture is perspective-correct (u and v when affine).
enum colour_attribute : int { attr_colour_q, attr_red, attr_green, attr_blue, attr_s, attr_t, colour_attribute_count };

enum class attribute_group : int { colour, texture, depth };

template <class C>
struct attributes {
  static constexpr bool infrared = C::spec.shading == shading_model::infrared;
  static constexpr bool textured = C::spec.texture != texture_mode::none;
  static constexpr int count = infrared ? int{attribute_count} : textured ? int{colour_attribute_count} : int{attr_s};

  // The names are static: a datapath function names each attribute's values (a scope) also
  // in the value domain, per pixel, and a local array would be built at every call.
  static constexpr std::array<const char*, attribute_count> ir_names = {"q", "intensity", "u", "v", "rx", "ry", "rz"};
  static constexpr std::array<const char*, colour_attribute_count> colour_names = {"q", "red", "green", "blue", "s", "t"};
  static constexpr const char* name(int a) {
    return infrared ? ir_names[static_cast<std::size_t>(a)] : colour_names[static_cast<std::size_t>(a)];
  }
  static constexpr attribute_group group(int a) {
    if (a == 0) return attribute_group::depth;
    if (infrared) return a == attr_u || a == attr_v ? attribute_group::texture : attribute_group::colour;
    return a >= attr_s ? attribute_group::texture : attribute_group::colour;
  }
  // Fraction bits below the attribute's unit that its gradients carry.
  static constexpr int fraction_bits(int a) {
    switch (group(a)) {
      case attribute_group::colour: return C::spec.fraction.colour;
      case attribute_group::texture: return C::spec.fraction.texture;
      case attribute_group::depth: return C::spec.fraction.depth;
    }
    return C::frac_bits;
  }
};

}  // namespace tailor::raster
