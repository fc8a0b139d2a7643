# The generator command (its command line is the library tailor::gen, in gen/).
add_library(tailor_catalogue catalogue.cpp)
target_compile_options(tailor_catalogue PRIVATE ${TAILOR_CATALOGUE_OPTIMISATION})  # the generator's catalogue (CMakeLists.txt)
target_link_libraries(tailor_catalogue PUBLIC tailor_examples tailor_raster tailor_board)
tailor_shading_units_register(tailor_catalogue)  # the tailor_shading_unit() calls (examples/CMakeLists.txt)

add_executable(tailor-gen tailor_gen_main.cpp)
target_link_libraries(tailor-gen PRIVATE tailor_catalogue tailor::gen)

# The FPGA flow (docs/bitgen.md); its timing sign-off checks are a library of their own (tested).
add_library(tailor_signoff timing_signoff.cpp)
target_include_directories(tailor_signoff PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tailor_signoff PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
add_executable(tailor-bitgen tailor_bitgen.cpp board_benchmark.cpp)
target_include_directories(tailor-bitgen PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(tailor-bitgen PRIVATE TAILOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(tailor-bitgen PRIVATE tailor_host tailor_signoff fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)

# The gv reference renderer's command (docs/gv-model.md): frames of gv scenes as PNGs.
add_executable(tailor-gv-reference tailor_gv_reference.cpp)
target_link_libraries(tailor-gv-reference PRIVATE tailor_reference fmt::fmt CLI11::CLI11)
