# The span-buffer rasteriser: datapaths and blocks (header templates) and its catalogue.
add_library(tailor_raster catalogue.cpp)
# The catalogue only traces blocks for the generator, once each: -O1 compiles it in half the time.
target_compile_options(tailor_raster PRIVATE -O1)
target_link_libraries(tailor_raster PUBLIC tailor_hls)
