# Benchmarks: they print figures (ratios, cycles, rates); tests never assert speed.
add_executable(hls_types_bench hls_types_bench.cpp)
target_link_libraries(hls_types_bench PRIVATE tailor_hls benchmark::benchmark)
