# Example blocks that exercise every construct of the HLS core.
add_library(tailor_examples catalogue.cpp)
target_link_libraries(tailor_examples PUBLIC tailor_hls)
