# The rasterisers: datapaths and blocks (header templates), the generator's catalogue, and the
# shipped tops compiled once (raster/tops.hpp).
# The catalogue and the tops' traces run once a program: the catalogue's optimisation
# (CMakeLists.txt) compiles them in about half the build type's time.
# The sanitizer configuration lists no top in its catalogue (raster/catalogue.cpp says why).
if(TAILOR_SANITIZE)
  add_library(tailor_raster catalogue.cpp)
  target_compile_definitions(tailor_raster PRIVATE TAILOR_CATALOGUE_WITHOUT_TOPS)
else()
  add_library(tailor_raster catalogue.cpp tops_trace_colour.cpp tops_trace_ir.cpp)
endif()
target_compile_options(tailor_raster PRIVATE ${TAILOR_CATALOGUE_OPTIMISATION})
target_link_libraries(tailor_raster PUBLIC tailor_hls)
# The tops' cycle models, at the build type's optimisation (they run every cycle). Not in the
# sanitizer configuration, which has no co-simulation.
if(NOT TAILOR_SANITIZE)
  add_library(tailor_tops tops_model_colour.cpp tops_model_ir.cpp)
  target_link_libraries(tailor_tops PUBLIC tailor_raster)
endif()
