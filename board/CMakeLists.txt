# The board blocks: host link, frame buffers and video out of the iCEBreaker build.
add_library(tailor_board catalogue.cpp)
target_compile_options(tailor_board PRIVATE ${TAILOR_CATALOGUE_OPTIMISATION})  # the generator's catalogue (CMakeLists.txt)
target_link_libraries(tailor_board PUBLIC tailor_examples tailor_hls)
