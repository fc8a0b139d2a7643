# Benchmarks: they print figures (ratios, cycles, rates); tests never assert speed. The target
# `benchmarks` builds them all (scripts/bench); `all` builds only those a test runs, so that
# scripts/test does not compile the others at -O3.
add_executable(hls_types_bench EXCLUDE_FROM_ALL hls_types_bench.cpp)
target_link_libraries(hls_types_bench PRIVATE tailor_hls benchmark::benchmark)

# The infrared pipeline: exact cycle figures, and timed views beside Mesa's llvmpipe.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(raster_bench EXCLUDE_FROM_ALL raster_bench.cpp)
target_link_libraries(raster_bench PRIVATE tailor_host tailor_tb tailor_raster tailor_tops benchmark::benchmark PkgConfig::OSMESA
                      Vraster_ir tailor_verilated)
target_include_directories(raster_bench PRIVATE ${PROJECT_BINARY_DIR}/apps/ir/gen)
add_dependencies(raster_bench Vraster_ir_verilated)

# The geometric visualisation: the C-sim's frames a second against llvmpipe drawing the same
# window triangles (a plain program: it times every frame of the plot, not one call).
add_executable(gv_llvmpipe_bench gv_llvmpipe_bench.cpp)
target_link_libraries(gv_llvmpipe_bench PRIVATE tailor_mesa_reference fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
add_subdirectory(gl)
add_custom_target(benchmarks DEPENDS hls_types_bench raster_bench gv_llvmpipe_bench gl_fps)
