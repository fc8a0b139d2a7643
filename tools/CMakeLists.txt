# The generator command.
add_library(tailor_catalogue catalogue.cpp)
target_link_libraries(tailor_catalogue PUBLIC tailor_examples tailor_raster tailor_board)

add_library(tailor_generator generator.cpp)
target_link_libraries(tailor_generator PUBLIC tailor_hls PRIVATE CLI11::CLI11)

add_executable(tailor-gen tailor_gen_main.cpp)
target_link_libraries(tailor-gen PRIVATE tailor_catalogue tailor_generator)
