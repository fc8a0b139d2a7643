# The HLS core: bit-accurate types, blocks, netlist, interpreter, Verilog emitter.
add_library(tailor_hls
  builder.cpp
  interpreter.cpp
  net_eval.cpp
  netlist.cpp
  registry.cpp
  metrics.cpp
  trace.cpp
  verilog.cpp
  verilog_names.cpp
)
target_include_directories(tailor_hls PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tailor_hls PUBLIC fmt::fmt)
