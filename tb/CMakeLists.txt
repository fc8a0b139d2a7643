# The co-simulation harness (the Verilated views are header-only: they need the model).
add_library(tailor_tb cosim.cpp board.cpp raster_run.cpp)
target_link_libraries(tailor_tb PUBLIC tailor_hls)
