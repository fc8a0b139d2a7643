# genfuzz: random blocks through the cycle model, the netlist interpreter, the Verilated RTL,
# lint and Yosys (docs/cosim.md, "Fuzzing the generator").

# The random-block generator, its source writer and its shrinker.
add_library(genfuzz_gen STATIC block_gen.cpp block_rules.cpp block_write.cpp block_shrink.cpp)
target_link_libraries(genfuzz_gen PUBLIC tailor_hls nlohmann_json::nlohmann_json)

# main() of every executable of random blocks (emit, run in three views).
add_library(genfuzz_runner STATIC runner.cpp)
target_link_libraries(genfuzz_runner PUBLIC tailor_tb ${CMAKE_DL_LIBS})

# The Verilator runtime as position-independent code: each block's Verilated model is a
# shared object that the runner loads, so the block's C++ is compiled only once.
add_library(genfuzz_verilated_pic STATIC
  ${TAILOR_VERILATOR_INCLUDE}/verilated.cpp
  ${TAILOR_VERILATOR_INCLUDE}/verilated_threads.cpp
  ${TAILOR_VERILATOR_INCLUDE}/verilated_fst_c.cpp)
set_target_properties(genfuzz_verilated_pic PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(genfuzz_verilated_pic SYSTEM PUBLIC ${TAILOR_VERILATOR_INCLUDE} ${TAILOR_VERILATOR_INCLUDE}/vltstd)
target_compile_definitions(genfuzz_verilated_pic PUBLIC VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_FST=1 VM_TRACE_VCD=0)
target_compile_options(genfuzz_verilated_pic PRIVATE -w -faligned-new)
target_link_libraries(genfuzz_verilated_pic PUBLIC ZLIB::ZLIB Threads::Threads)

# The driver: writes blocks, runs the long fuzzing loop, shrinks, replays reproducers. It
# compiles each block against the libraries of this build.
set(genfuzz_ccache "")
if(CCACHE_PROGRAM)
  set(genfuzz_ccache ${CCACHE_PROGRAM})
endif()
find_program(GENFUZZ_IVERILOG_PROGRAM iverilog)
find_program(GENFUZZ_VVP_PROGRAM vvp)
set(genfuzz_iverilog "")
set(genfuzz_vvp "")
if(GENFUZZ_IVERILOG_PROGRAM AND GENFUZZ_VVP_PROGRAM)
  set(genfuzz_iverilog ${GENFUZZ_IVERILOG_PROGRAM})
  set(genfuzz_vvp ${GENFUZZ_VVP_PROGRAM})
endif()
add_executable(genfuzz driver.cpp)
target_link_libraries(genfuzz PRIVATE genfuzz_gen)
target_compile_definitions(genfuzz PRIVATE
  GENFUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GENFUZZ_CXX="${CMAKE_CXX_COMPILER}"
  GENFUZZ_CCACHE="${genfuzz_ccache}"
  GENFUZZ_VERILATOR="${VERILATOR_EXECUTABLE}"
  GENFUZZ_VERILATOR_INCLUDE="${TAILOR_VERILATOR_INCLUDE}"
  GENFUZZ_IVERILOG="${genfuzz_iverilog}"
  GENFUZZ_VVP="${genfuzz_vvp}"
  GENFUZZ_VERILATED_PIC="$<TARGET_FILE:genfuzz_verilated_pic>"
  GENFUZZ_LIBS="$<TARGET_FILE:genfuzz_runner>|$<TARGET_FILE:tailor_tb>|$<TARGET_FILE:tailor_cosim>|$<TARGET_FILE:tailor_hls>|$<TARGET_LINKER_FILE:fmt::fmt>")
add_dependencies(genfuzz genfuzz_runner genfuzz_verilated_pic tailor_tb tailor_hls)

# The generator's own consistency over many seeds: every block re-types, survives its JSON
# form, and every shrinking step leaves a block that re-types (no compiler needed).
add_test(NAME genfuzz.generator_selftest COMMAND genfuzz selftest --count 300)
set_tests_properties(genfuzz.generator_selftest PROPERTIES LABELS unit)

# ---- fixed seeds in ctest ----
# Each seed is a random block written at build time, compiled into one executable, emitted,
# Verilated into a plugin, and run for 5000 cycles in three views (label cosim); every
# module passes lint -Wall and Yosys synth_ice40 + check -assert (label synth).
# The seeds leave out the features of open bugs (GENFUZZ_AVOID, comma-separated; known_bugs/
# has their reproducers as disabled tests): drop a tag from the list when its bug is fixed.
set(GENFUZZ_AVOID "")
set(genfuzz_avoid_args "")
if(GENFUZZ_AVOID)
  set(genfuzz_avoid_args --avoid ${GENFUZZ_AVOID})
endif()
# A sample of six (each costs half a minute of the build): scripts/genfuzz's long run goes
# through these seeds and every later one (docs/cosim.md, "The long run").
set(GENFUZZ_SEEDS 1 2 3 4 5 6)
# Emitted again with every equality printed as an inequality: all of them, so that a change in
# what the tracer folds (or in the generator's choices) cannot move the one fault out of sight.
# Each seed's random outputs hide many faults behind saturations; comparisons gate when()s.
set(GENFUZZ_FAULT_SEED 2)
set(GENFUZZ_FAULT eq:ne:all)
set(genfuzz_gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(genfuzz_sources "")
foreach(seed ${GENFUZZ_SEEDS})
  add_custom_command(
    OUTPUT ${genfuzz_gen}/block_${seed}.cpp
    BYPRODUCTS ${genfuzz_gen}/block_${seed}.stamp
    COMMAND genfuzz write --seed ${seed} --size 1 ${genfuzz_avoid_args} --entry ${seed}
            --out ${genfuzz_gen}/block_${seed}.cpp --graph ${genfuzz_gen}/block_${seed}.json
    COMMAND ${CMAKE_COMMAND} -E touch ${genfuzz_gen}/block_${seed}.stamp
    DEPENDS genfuzz
    COMMENT "genfuzz: writing random block ${seed}"
    VERBATIM)
  list(APPEND genfuzz_sources ${genfuzz_gen}/block_${seed}.cpp)
endforeach()
add_executable(genfuzz_blocks ${genfuzz_sources})
target_link_libraries(genfuzz_blocks PRIVATE genfuzz_runner)
# -O0: large template instantiations that run a few thousand cycles (the long run uses -O1).
target_compile_options(genfuzz_blocks PRIVATE -O0 -w)

set(genfuzz_makeflags "OPT_FAST=-O1 OPT_SLOW=-O0")
if(TAILOR_CCACHE)
  string(APPEND genfuzz_makeflags " OBJCACHE=${TAILOR_CCACHE}")
endif()
# genfuzz_rtl(<name> <seed> [emit options]): the block's Verilog and its Verilated plugin.
function(genfuzz_rtl name seed)
  set(dir ${genfuzz_gen}/${name})
  add_custom_command(
    OUTPUT ${dir}/v/all.v ${dir}/v/Vgenfuzz_adapter.hpp
    BYPRODUCTS ${dir}/v/modules/modules.txt ${dir}/v/netlist.txt ${dir}/emit.stamp
    COMMAND genfuzz_blocks emit ${seed} --out-dir ${dir}/v ${ARGN}
    COMMAND ${CMAKE_COMMAND} -E touch ${dir}/emit.stamp
    DEPENDS genfuzz_blocks
    COMMENT "genfuzz: emitting random block ${name}"
    VERBATIM)
  add_custom_command(
    OUTPUT ${dir}/obj/Vgenfuzz__ALL.a
    # (Not cmake/quiet.sh: it exits 0 when its command fails.)
    COMMAND sh -c "\"$0\" \"$@\" > ${dir}/verilator.log 2>&1 || { cat ${dir}/verilator.log; exit 1; }"
            ${VERILATOR_EXECUTABLE} --cc --build -j 2 --trace-fst --prefix Vgenfuzz --Mdir ${dir}/obj
            -CFLAGS -fPIC -MAKEFLAGS ${genfuzz_makeflags} ${dir}/v/all.v
    DEPENDS ${dir}/v/all.v
    COMMENT "genfuzz: Verilating random block ${name}"
    VERBATIM)
  add_custom_target(genfuzz_verilated_${name} DEPENDS ${dir}/obj/Vgenfuzz__ALL.a)
  add_library(genfuzz_rtl_${name} MODULE rtl_plugin.cpp ${dir}/v/Vgenfuzz_adapter.hpp)
  target_include_directories(genfuzz_rtl_${name} PRIVATE ${dir}/v ${dir}/obj ${PROJECT_SOURCE_DIR})
  target_link_libraries(genfuzz_rtl_${name} PRIVATE ${dir}/obj/Vgenfuzz__ALL.a genfuzz_verilated_pic)
  target_compile_options(genfuzz_rtl_${name} PRIVATE -O1 -w)
  add_dependencies(genfuzz_rtl_${name} genfuzz_verilated_${name})
endfunction()

foreach(seed ${GENFUZZ_SEEDS})
  genfuzz_rtl(${seed} ${seed})
  add_test(NAME genfuzz.seed_${seed}
    COMMAND genfuzz_blocks run ${seed} --rtl $<TARGET_FILE:genfuzz_rtl_${seed}> --cycles 5000 --seed ${seed}
            --fst ${CMAKE_CURRENT_BINARY_DIR}/genfuzz_${seed}.fst)
  set_tests_properties(genfuzz.seed_${seed} PROPERTIES LABELS cosim)
  add_test(NAME genfuzz.seed_${seed}_lint_and_synth
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_modules.sh ${genfuzz_gen}/${seed}/v/modules ${PROJECT_SOURCE_DIR}/scripts/check-verilog)
  set_tests_properties(genfuzz.seed_${seed}_lint_and_synth PROPERTIES LABELS synth)
endforeach()

# The harness catches a broken emitter: a seed's equalities printed as inequalities make
# the RTL alone disagree (the run exits 0 only then).
genfuzz_rtl(fault ${GENFUZZ_FAULT_SEED} --inject-fault ${GENFUZZ_FAULT})
add_test(NAME genfuzz.broken_emitter_is_caught
  COMMAND genfuzz_blocks run ${GENFUZZ_FAULT_SEED} --rtl $<TARGET_FILE:genfuzz_rtl_fault> --cycles 5000
          --seed ${GENFUZZ_FAULT_SEED} --expect-mismatch rtl)
set_tests_properties(genfuzz.broken_emitter_is_caught PROPERTIES LABELS cosim)

# Reproducers of bugs the fuzzer found. regressions/: fixed bugs, each a test that fails
# without its fix (the whole pipeline at test time: compile, emit, Verilate, three views).
# known_bugs/: open bugs (docs/cosim.md lists them), disabled tests that pass once fixed.
file(GLOB genfuzz_regressions CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/*.cpp)
foreach(bug ${genfuzz_regressions})
  get_filename_component(name ${bug} NAME_WE)
  add_test(NAME genfuzz.regression_${name} COMMAND genfuzz replay ${bug} --out ${CMAKE_CURRENT_BINARY_DIR}/regression_${name})
  set_tests_properties(genfuzz.regression_${name} PROPERTIES LABELS cosim)
endforeach()
file(GLOB genfuzz_known_bugs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/known_bugs/*.cpp)
foreach(bug ${genfuzz_known_bugs})
  get_filename_component(name ${bug} NAME_WE)
  add_test(NAME genfuzz.known_bug_${name} COMMAND genfuzz replay ${bug} --out ${CMAKE_CURRENT_BINARY_DIR}/known_bug_${name})
  set_tests_properties(genfuzz.known_bug_${name} PROPERTIES LABELS cosim DISABLED TRUE)
endforeach()
