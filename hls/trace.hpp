// Tracing: runs a traced block's behaviour() once and records it, with its children, as a design.
#pragma once

#include <utility>

#include "hls/block.hpp"
#include "hls/netlist.hpp"

namespace hls {

// Traces b (children first) into d; returns the name of b's module in d. Modules that
// trace to the same netlist are shared; different ones with one name get _2, _3 ...
std::string trace_block(block_base& b, net::design& d);

template <template <class> class B, class... Args>
net::design trace(Args&&... args) {
  B<traced_domain> top(std::forward<Args>(args)...);
  net::design d;
  trace_block(top, d);
  return d;
}

}  // namespace hls
