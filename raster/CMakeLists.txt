# The span-buffer rasteriser: datapaths and blocks (header templates) and its catalogue.
add_library(tailor_raster catalogue.cpp)
target_compile_options(tailor_raster PRIVATE ${TAILOR_CATALOGUE_OPTIMISATION})  # the generator's catalogue (CMakeLists.txt)
target_link_libraries(tailor_raster PUBLIC tailor_hls)
