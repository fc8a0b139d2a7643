# The HLS core (tailor::hls): bit-accurate types, blocks, netlist, interpreter, Verilog emitter.
add_library(tailor_hls
  builder.cpp
  fault_injection.cpp
  interpreter.cpp
  net_eval.cpp
  netlist.cpp
  registry.cpp
  rtl_adapter.cpp
  metrics.cpp
  trace.cpp
  verilog.cpp
  verilog_names.cpp
  verilog_naming.cpp
)
add_library(tailor::hls ALIAS tailor_hls)
set_target_properties(tailor_hls PROPERTIES EXPORT_NAME hls)
# gnu++20: unsigned __int128 is an integral type only with GNU extensions, which CMake's
# default (CXX_EXTENSIONS on) gives a user's target through this feature.
target_compile_features(tailor_hls PUBLIC cxx_std_20)
target_include_directories(tailor_hls PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/tailor>)
target_link_libraries(tailor_hls PUBLIC fmt::fmt)
