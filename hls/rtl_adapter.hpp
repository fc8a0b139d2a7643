// The C++ port adapter that the co-simulation harness uses to drive a Verilated model by port
// index: a generated header that maps each index to the model's member of that port's name.
#pragma once

#include <string>

#include "hls/netlist.hpp"

namespace hls::net {

// The adapter for the top module of `d`; `generator` names the program that wrote it, for
// its first line.
std::string emit_rtl_adapter(const design& d, const std::string& model_class, const std::string& adapter_name,
                             const std::string& generator = "hls::net::emit_rtl_adapter");

}  // namespace hls::net
