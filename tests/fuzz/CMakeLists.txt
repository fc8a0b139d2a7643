# Fuzzers of every parser a user feeds, in the sanitizer configuration only (TAILOR_SANITIZE):
# scene files, OBJ meshes, the board's link protocol, tailor-gen's parameters. ctest runs each
# for a fixed number of inputs (label fuzz); scripts/fuzz runs them longer.

# GCC's trace-pc coverage guides the engine (fuzz_engine.cpp): on the targets, and on the
# host library that the scene and OBJ targets exercise, which then needs the callback.
set(coverage -fsanitize-coverage=trace-pc)
add_library(tailor_fuzz_coverage STATIC coverage.cpp)
target_include_directories(tailor_fuzz_coverage PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(tailor_host PRIVATE ${coverage})
target_link_libraries(tailor_host PUBLIC tailor_fuzz_coverage)

add_library(tailor_fuzz_engine STATIC fuzz_engine.cpp)
target_link_libraries(tailor_fuzz_engine PUBLIC tailor_fuzz_coverage fmt::fmt)

# tailor_fuzzer(<name> <runs> <max bytes> <libraries...>): fuzz_<name> from fuzz_<name>.cpp,
# and the test fuzz.<name>: the seeds in seeds/<name> (if any) and <runs> mutated inputs.
function(tailor_fuzzer name runs max_len)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_options(fuzz_${name} PRIVATE ${coverage})
  target_link_libraries(fuzz_${name} PRIVATE tailor_fuzz_engine ${ARGN})
  set(seeds "")
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name})
  endif()
  add_test(NAME fuzz.${name}
           COMMAND fuzz_${name} -runs=${runs} -max_len=${max_len} -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 600)
endfunction()

# Run lengths: a minute or two each on the 2-core CI machine. The link's inputs run the board
# core's cycle model at 40 clocks a byte, about one input a second: its test starts first, so
# that the others run beside it.
tailor_fuzzer(scene 3000 4096 tailor_host tailor_reference tailor_tb tailor_raster)
tailor_fuzzer(obj 8000 4096 tailor_host)
tailor_fuzzer(link 80 256 tailor_host tailor_board)
tailor_fuzzer(gen 10000 256 tailor_catalogue)
set_tests_properties(fuzz.link PROPERTIES COST 1000)
