# Example blocks that exercise every construct of the HLS core.
add_library(tailor_examples catalogue.cpp)
target_compile_options(tailor_examples PRIVATE ${TAILOR_CATALOGUE_OPTIMISATION})  # the generator's catalogue (CMakeLists.txt)
target_link_libraries(tailor_examples PUBLIC tailor_hls)

# Shading units of a user's own, one registration each: the generator knows the configuration's
# unit, fill and top, and tests/ tests them in every view (docs/raster.md, "Writing a shading
# unit of your own"; cmake/TailorShadingUnit.cmake).
include(TailorShadingUnit)
tailor_shading_unit(ir_thermal HEADER thermal_palette.hpp)
