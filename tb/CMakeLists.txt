# The co-simulation harness (tailor::cosim; the Verilated view is header-only: it needs the
# model), and the rasteriser's board model and frame runs on top of it (tailor_tb).
add_library(tailor_cosim cosim.cpp port_index.cpp streams.cpp)
add_library(tailor::cosim ALIAS tailor_cosim)
set_target_properties(tailor_cosim PROPERTIES EXPORT_NAME cosim)
target_link_libraries(tailor_cosim PUBLIC tailor_hls)
if(TAILOR_CORE_ONLY)
  return()
endif()
add_library(tailor_tb board.cpp raster_run.cpp colour_run.cpp)
target_link_libraries(tailor_tb PUBLIC tailor_cosim)
