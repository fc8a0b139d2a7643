// A frame's job of one configuration as another's with the same records: a configuration that differs only in its pixels and shading unit.
#pragma once

#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "raster/frame.hpp"
#include "raster/packing.hpp"

namespace tailor::raster {

// Configurations whose triangles, shading records and frame constants have the same fields at
// the same widths: the host code and command lists of one serve the other.
template <class A, class B>
inline constexpr bool same_records = packed_bits<input_triangle<A, hls::value_domain>> ==
                                         packed_bits<input_triangle<B, hls::value_domain>> &&
                                     packed_bits<shading_record<A, hls::value_domain>> ==
                                         packed_bits<shading_record<B, hls::value_domain>> &&
                                     packed_bits<frame_constants<A, hls::value_domain>> ==
                                         packed_bits<frame_constants<B, hls::value_domain>>;

// A value's leaves, in order, into a value of another type with the same leaves.
template <class To, class From>
To same_leaves(const From& from) {
  std::vector<std::pair<int, hls::u128>> leaves;
  auto copy = from;
  hls::for_each_leaf_value(copy, [&](auto& leaf) {
    leaves.emplace_back(std::remove_cvref_t<decltype(leaf)>::width, leaf.to_bits());
  });
  To to;
  std::size_t i = 0;
  hls::for_each_leaf_value(to, [&](auto& leaf) {
    using L = std::remove_cvref_t<decltype(leaf)>;
    if (i >= leaves.size() || leaves[i].first != L::width) throw std::logic_error("same_leaves: the types' leaves differ");
    leaf = L::from_bits(leaves[i++].second);
  });
  if (i != leaves.size()) throw std::logic_error("same_leaves: the types' leaves differ");
  return to;
}

template <class To, class From>
frame_job<To> job_as(const frame_job<From>& job) {
  static_assert(same_records<To, From>, "job_as: the configurations' records differ");
  frame_job<To> out;
  for (const auto& t : job.triangles) out.triangles.push_back(same_leaves<input_triangle<To, hls::value_domain>>(t));
  out.constants = same_leaves<frame_constants<To, hls::value_domain>>(job.constants);
  out.texture_words = job.texture_words;
  out.texture_base = job.texture_base;
  return out;
}

}  // namespace tailor::raster
