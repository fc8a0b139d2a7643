# Tests: unit (native, fast), cosim (three views with Verilated RTL), synth (lint and Yosys
# on the shipped Verilog), and compile-time misuse checks.
include(GoogleTest)
# The sanitizer configuration (TAILOR_SANITIZE) has the unit tests below, labelled sanitize,
# and the fuzzers; the rest needs Verilated models or the release tools.
set(unit_label unit)
if(TAILOR_SANITIZE)
  set(unit_label sanitize)
endif()
# The tests' own objects at -O1 (the libraries they test keep the build type's -O3): -O3 spends
# twice as long compiling a test as -O1, and the suite runs no faster for it.
if(NOT TAILOR_SANITIZE)
  add_compile_options(-O1)
endif()

# ---- unit ----
add_executable(unit_tests
  hls/block_test.cpp
  hls/fixed_test.cpp
  hls/int_exhaustive_signed_test.cpp
  hls/int_exhaustive_unsigned_test.cpp
  hls/int_random_test.cpp
  hls/naming_test.cpp
  hls/netlist_test.cpp
  hls/traced_test.cpp
  hls/streams_test.cpp
  hls/verilog_golden_test.cpp
  examples/divider_test.cpp
  examples/fifo_test.cpp
  examples/mac_test.cpp
  examples/uart_tx_test.cpp
  board/pinout_test.cpp
  bitgen/signoff_test.cpp
)
target_link_libraries(unit_tests PRIVATE tailor_examples tailor_tb tailor_signoff GTest::gtest_main)

add_executable(raster_unit_tests
  raster/raster_test.cpp
  raster/scene_test.cpp
  raster/setup_test.cpp
  raster/config_test.cpp
  raster/span_db_test.cpp
  raster/perspective_test.cpp
  raster/serial_fill_test.cpp
  raster/pixel_packer_test.cpp
  raster/depth_test.cpp
)
target_link_libraries(raster_unit_tests PRIVATE tailor_host tailor_reference tailor_tb tailor_raster GTest::gtest_main)
gtest_discover_tests(raster_unit_tests PROPERTIES LABELS ${unit_label} DISCOVERY_TIMEOUT 60)
# The gv host (lighting, scene statements, primitives) and its reference renderer: host
# libraries only, so it builds without the rasteriser. The reference's frames of the built-in
# scene are written to gv_frames/ in this folder, to be looked at.
add_executable(gv_unit_tests
  host/lighting_test.cpp
  host/gv_scene_test.cpp
  reference/gv_reference_test.cpp
)
target_link_libraries(gv_unit_tests PRIVATE tailor_host tailor_reference GTest::gtest_main)
target_compile_definitions(gv_unit_tests PRIVATE TAILOR_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
gtest_discover_tests(gv_unit_tests PROPERTIES LABELS ${unit_label} DISCOVERY_TIMEOUT 60)
# The gv frames through the colour C-sim, against the reference (PNGs in gv_frames/).
add_executable(gv_frame_tests raster/colour_csim_test.cpp)
target_link_libraries(gv_frame_tests PRIVATE tailor_host tailor_reference GTest::gtest_main)
target_compile_definitions(gv_frame_tests PRIVATE TAILOR_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# Under the sanitizers the per-pixel specification's frames are a third of the release build's
# (every third plot frame, 16 random frames of 40): the release build runs them all.
if(TAILOR_SANITIZE)
  target_compile_definitions(gv_frame_tests PRIVATE TAILOR_FRAME_SAMPLE=3)
endif()
gtest_discover_tests(gv_frame_tests PROPERTIES LABELS ${unit_label} DISCOVERY_TIMEOUT 60)
# The texture sampler: its C-sim function against a reference, its cycle model against the
# function, and the texel cache's hit rates (printed).
add_executable(gv_texture_tests raster/texture_test.cpp)
target_link_libraries(gv_texture_tests PRIVATE tailor_raster GTest::gtest_main)
target_include_directories(gv_texture_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(gv_texture_tests PROPERTIES LABELS ${unit_label} DISCOVERY_TIMEOUT 60)
# OSMesa's llvmpipe drawing the gv frames (reference/osmesa_renderer): llvmpipe on one thread,
# within a bar of the reference (PNGs in gv_frames/). Not in the sanitizer configuration (no
# tailor_mesa_reference there).
if(NOT TAILOR_SANITIZE)
  add_executable(gv_osmesa_tests reference/osmesa_renderer_test.cpp)
  target_link_libraries(gv_osmesa_tests PRIVATE tailor_mesa_reference tailor_reference GTest::gtest_main)
  target_compile_definitions(gv_osmesa_tests PRIVATE TAILOR_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  gtest_discover_tests(gv_osmesa_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endif()
target_compile_definitions(unit_tests PRIVATE TAILOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(unit_tests PROPERTIES LABELS ${unit_label} DISCOVERY_TIMEOUT 60)
if(TAILOR_SANITIZE)
  add_subdirectory(fuzz)
  return()
endif()

# ---- misuse rejected at compile time, with a readable message ----
function(compile_fail name expect)
  add_test(NAME compile_fail.${name}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}
            -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/${name}.cpp "-DEXPECT=${expect}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/run.cmake)
  set_tests_properties(compile_fail.${name} PROPERTIES LABELS unit)
endfunction()
compile_fail(width_out_of_range "integer width must be at most 128 bits")
compile_fail(zero_width "integer width must be at least 1 bit")
compile_fail(result_too_wide "would be wider than 128 bits")
# A lossy conversion is a deleted overload, so that the traits tell the truth: copy
# initialisation gets the compiler's "conversion ... requested", construction and assignment
# show the rule on the deleted declaration.
compile_fail(lossy_narrowing "to non-scalar type")
compile_fail(lossy_sign "to non-scalar type")
compile_fail(lossy_direct_init "implicit conversion could lose a value")
compile_fail(lossy_sum "implicit conversion could lose a value")
compile_fail(lossy_fixed "to non-scalar type")
compile_fail(lossy_fixed_assignment "implicit fixed-point conversion could lose a value")
compile_fail(constant_does_not_fit "the constant does not fit")
compile_fail(if_on_traced "a traced value cannot be a C++ condition")
compile_fail(ternary_on_traced "a traced value cannot be a C++ condition")
compile_fail(behaviour_is_not_an_entry_point "is protected within this context")
# Configurations that cannot work (raster/config.hpp), each refused with its reason.
compile_fail(config_infrared_in_colour "infrared shading makes sensor counts, which need a grey pixel format")
compile_fail(config_depth_bits "a depth buffer has 16 or 24 bits")
compile_fail(config_depth_lanes "a depth buffer reads and writes its bank per pixel")
compile_fail(config_frame_too_large "the frame does not fit its banks")
compile_fail(config_guard_band "the guard band 2^G must cover the frame")
compile_fail(config_span_buffer_entries "a span buffer needs entries per line and insertion units")
compile_fail(pixel_format_too_wide "more than 32 bits a pixel does not fit a 32-bit bank word")
compile_fail(depth_format_bad_width "16-bit depth (two a word, tags on chip) or 24-bit depth")

# ---- cosim: Verilog emitted at build time, Verilated, run beside the other views ----
add_executable(tailor-gen-test support/test_generator.cpp)
target_link_libraries(tailor-gen-test PRIVATE tailor_catalogue tailor::gen)

set(GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_executable(cosim_tests cosim/examples_cosim_test.cpp cosim/zoo_cosim_test.cpp cosim/board_cosim_test.cpp)
target_link_libraries(cosim_tests PRIVATE tailor_examples tailor_host tailor_tb GTest::gtest_main)
target_include_directories(cosim_tests PRIVATE ${GEN})

function(cosim_model prefix block)
  tailor_emit(${GEN}/${prefix}.v ${GEN}/${prefix}_adapter.hpp ${prefix} tailor-gen-test ${block} ${ARGN})
  target_sources(cosim_tests PRIVATE ${GEN}/${prefix}_adapter.hpp)
  tailor_verilated_model(cosim_tests ${prefix} ${GEN}/${prefix}.v)
endfunction()
cosim_model(Vuart_tx_c4 uart_tx)
cosim_model(Vuart_tx_c4_fault uart_tx --inject-fault eq:ne)
cosim_model(Vfifo_w16_d512 fifo)
cosim_model(Vmac16 mac16)
cosim_model(Vmac16_fault mac16 --inject-fault add:sub)
cosim_model(Vdivider_w16_n4 divider -p width=16 -p stages=4)
cosim_model(Vdivider_w8_n8 divider -p width=8 -p stages=8)
cosim_model(Vzoo_s7_u9 zoo_s7_u9)
cosim_model(Vzoo_u1_s3 zoo_u1_s3)
cosim_model(Vzoo_s33_s31 zoo_s33_s31)
cosim_model(Vzoo_u64_u64 zoo_u64_u64)
cosim_model(Vzoo_s65_u40 zoo_s65_u40)
cosim_model(Vzoo_u100_s127 zoo_u100_s127)
cosim_model(Vcounter counter)
cosim_model(Vchooser chooser)
cosim_model(Vscaler scaler)
cosim_model(Vmemories memories)
cosim_model(Vcounter_pair counter_pair)
cosim_model(Vtwo_slices two_slices)
cosim_model(Vchained_pipelines chained_pipelines)
cosim_model(Vkeyword_names keyword_names)
cosim_model(Vuart_rx_c4 uart_rx -p cycles_per_bit=4)
cosim_model(Vdisplay_board_c4 display_board -p cycles_per_bit=4)
gtest_discover_tests(cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 60)

# The rasteriser in every view (its own executable: the Verilated tops are large; they are
# built once, for tailor-ir, and linked here).
add_executable(raster_cosim_tests cosim/raster_cosim_test.cpp)
target_link_libraries(raster_cosim_tests PRIVATE tailor_host tailor_tb tailor_raster tailor_tops GTest::gtest_main
                      Vraster_ir Vraster_ir_serial tailor_verilated)
target_include_directories(raster_cosim_tests PRIVATE ${PROJECT_BINARY_DIR}/apps/ir/gen)
add_dependencies(raster_cosim_tests Vraster_ir_verilated Vraster_ir_serial_verilated)
add_executable(raster_blocks_cosim_tests cosim/raster_blocks_cosim_test.cpp)
target_link_libraries(raster_blocks_cosim_tests PRIVATE tailor_host tailor_tb tailor_raster GTest::gtest_main)
target_include_directories(raster_blocks_cosim_tests PRIVATE ${GEN})
foreach(block setup_parallel_ir setup_serial_ir span_walker_ir span_inserter_ir span_filler_ir serial_fill_ir)
  tailor_emit(${GEN}/V${block}.v ${GEN}/V${block}_adapter.hpp V${block} tailor-gen-test ${block})
  target_sources(raster_blocks_cosim_tests PRIVATE ${GEN}/V${block}_adapter.hpp)
  tailor_verilated_model(raster_blocks_cosim_tests V${block} ${GEN}/V${block}.v)
endforeach()
tailor_emit(${GEN}/Vfifo_d4.v ${GEN}/Vfifo_d4_adapter.hpp Vfifo_d4 tailor-gen-test span_fifo_ir)
target_sources(raster_blocks_cosim_tests PRIVATE ${GEN}/Vfifo_d4_adapter.hpp)
tailor_verilated_model(raster_blocks_cosim_tests Vfifo_d4 ${GEN}/Vfifo_d4.v)
gtest_discover_tests(raster_blocks_cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 120)
# The geometric-visualisation pixel units: packers and depth units at test sizes.
add_executable(gv_pixel_cosim_tests cosim/gv_pixel_cosim_test.cpp)
target_link_libraries(gv_pixel_cosim_tests PRIVATE tailor_tb tailor_raster GTest::gtest_main)
target_include_directories(gv_pixel_cosim_tests PRIVATE ${GEN})
foreach(block pixel_packer_rgb555 pixel_packer_rgba8888_n2 pixel_packer_grey14_n6 depth_unit_d16_w64 depth_unit_d24_w64
              depth_unit_d16 depth_unit_d24)
  tailor_emit(${GEN}/V${block}.v ${GEN}/V${block}_adapter.hpp V${block} tailor-gen-test ${block})
  target_sources(gv_pixel_cosim_tests PRIVATE ${GEN}/V${block}_adapter.hpp)
  tailor_verilated_model(gv_pixel_cosim_tests V${block} ${GEN}/V${block}.v)
endforeach()
gtest_discover_tests(gv_pixel_cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 120)

# The geometric visualisation's blocks in every view (an executable of their own), and one
# emitted with a fault that the harness must catch.
add_executable(gv_blocks_cosim_tests cosim/gv_blocks_cosim_test.cpp)
target_link_libraries(gv_blocks_cosim_tests PRIVATE tailor_tb tailor_raster GTest::gtest_main)
target_include_directories(gv_blocks_cosim_tests PRIVATE ${GEN})
foreach(model "Vperspective_divider_gv" "Vperspective_divider_gv_fault;--inject-fault;add:sub")
  list(POP_FRONT model prefix)
  tailor_emit(${GEN}/${prefix}.v ${GEN}/${prefix}_adapter.hpp ${prefix} tailor-gen-test perspective_divider_gv ${model})
  target_sources(gv_blocks_cosim_tests PRIVATE ${GEN}/${prefix}_adapter.hpp)
  tailor_verilated_model(gv_blocks_cosim_tests ${prefix} ${GEN}/${prefix}.v)
endforeach()
# The setup and walk at the gv configuration's widths (the same source as the ir blocks).
foreach(block setup_serial_gv span_walker_gv)
  tailor_emit(${GEN}/V${block}.v ${GEN}/V${block}_adapter.hpp V${block} tailor-gen-test ${block})
  target_sources(gv_blocks_cosim_tests PRIVATE ${GEN}/V${block}_adapter.hpp)
  tailor_verilated_model(gv_blocks_cosim_tests V${block} ${GEN}/V${block}.v)
endforeach()
gtest_discover_tests(gv_blocks_cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 60)

# The texture sampler in three views: the shipped RGB555 configuration and a small RGBA8888 one.
add_executable(gv_texture_cosim_tests cosim/gv_texture_cosim_test.cpp)
target_link_libraries(gv_texture_cosim_tests PRIVATE tailor_tb tailor_raster GTest::gtest_main)
target_include_directories(gv_texture_cosim_tests PRIVATE ${GEN} ${PROJECT_SOURCE_DIR})
foreach(block texture_sampler_bilinear_rgb555 texture_sampler_small_rgba8888)
  tailor_emit(${GEN}/V${block}.v ${GEN}/V${block}_adapter.hpp V${block} tailor-gen-test ${block})
  target_sources(gv_texture_cosim_tests PRIVATE ${GEN}/V${block}_adapter.hpp)
  tailor_verilated_model(gv_texture_cosim_tests V${block} ${GEN}/V${block}.v)
endforeach()
gtest_discover_tests(gv_texture_cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 120)

# Every configuration with a shading unit of its own (tailor_shading_unit(), examples/CMakeLists.txt)
# in every view: its unit, its fill and its top (cmake/TailorShadingUnit.cmake).
get_property(shading_units GLOBAL PROPERTY TAILOR_SHADING_UNITS)
foreach(unit IN LISTS shading_units)
  tailor_shading_unit_tests(${unit} GENERATOR tailor-gen-test GEN_DIR ${GEN} SOURCE cosim/shading_unit_cosim_test.cpp)
endforeach()

# The whole fly-by through the main job: every frame in every view and both partitions.
# Each frame's hash and cycle counts as recorded (docs/report.md, "Records").
add_test(NAME ir.flyby_every_view COMMAND tailor-ir --netlist-every 20 --no-frames -o ${CMAKE_CURRENT_BINARY_DIR}/ir_flyby
                                          --expect ${PROJECT_SOURCE_DIR}/tests/golden/ir_flyby.json)
set_tests_properties(ir.flyby_every_view PROPERTIES LABELS cosim TIMEOUT 1200)
add_test(NAME ir.flyby_serial_as_recorded COMMAND tailor-ir --serial-setup --no-host-partition --no-frames
                                                  -o ${CMAKE_CURRENT_BINARY_DIR}/ir_flyby_serial
                                                  --expect ${PROJECT_SOURCE_DIR}/tests/golden/ir_flyby_serial.json)
set_tests_properties(ir.flyby_serial_as_recorded PROPERTIES LABELS cosim TIMEOUT 1200)

gtest_discover_tests(raster_cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 120)

# ---- the shipped Verilog: up to date, lint-clean, synthesisable ----
add_test(NAME rtl.up_to_date COMMAND tailor-gen check --rtl-dir ${PROJECT_SOURCE_DIR}/rtl)
# Names from the source (docs/verilog.md, "Anonymous names, the warning and the goal").
add_test(NAME rtl.naming_goal COMMAND tailor-gen names --rtl-dir ${PROJECT_SOURCE_DIR}/rtl --require-goal)
add_test(NAME rtl.no_unnamed_registers
  COMMAND sh -c "$<TARGET_FILE:tailor-gen> check --rtl-dir ${PROJECT_SOURCE_DIR}/rtl 2>&1 | grep 'without a source name' && exit 1 || exit 0")
set_tests_properties(rtl.up_to_date rtl.naming_goal rtl.no_unnamed_registers PROPERTIES LABELS unit)
file(GLOB shipped_verilog CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/rtl/*.v)
foreach(v ${shipped_verilog})
  get_filename_component(module ${v} NAME_WE)
  set(expect "")
  if(module STREQUAL "mac16")
    set(expect --expect SB_MAC16=1)
  elseif(module STREQUAL "fifo_w16_d512")
    set(expect --expect SB_RAM40_4K=2)
  elseif(module STREQUAL "depth_unit_d16")
    set(expect --expect SB_RAM40_4K=96)  # the frame tags, 98304 x 4 bits, in block RAM
  elseif(module STREQUAL "texture_sampler_rgb555_s128_l8")
    # The texel cache in block RAM: four quadrants of 512 texels and of 128 tags, 2 RAMs each.
    set(expect --expect SB_RAM40_4K=16 --expect SB_MAC16=16)
  endif()
  # The modules whose iCE40 cells are counted go through synth_ice40; the others through
  # Yosys's generic synthesis and the same checks (its LUT mapping takes minutes on the large
  # datapaths), and scripts/bench maps every one of them (bench/rtl_synth.sh).
  set(coarse "")
  if(NOT expect)
    set(coarse --coarse)
  endif()
  add_test(NAME rtl.${module} COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-verilog ${coarse} ${v} ${expect})
  set_tests_properties(rtl.${module} PROPERTIES LABELS synth)
endforeach()

# Reserved words of SystemVerilog, C++ and Verilator as source names: the emitted modules are
# lint-clean (no SYMRSVDWORD) and synthesise.
add_test(NAME verilog.keyword_names_lint_and_synth
  COMMAND sh -c "rm -rf keyword_names && $<TARGET_FILE:tailor-gen-test> emit keyword_names -o keyword_names && ${PROJECT_SOURCE_DIR}/scripts/check-verilog keyword_names/keyword_names.v && ${PROJECT_SOURCE_DIR}/scripts/check-verilog keyword_names/interface_.v"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(verilog.keyword_names_lint_and_synth PROPERTIES LABELS synth)

# ---- the examples in docs/ compile and run, so the docs cannot rot ----
add_executable(extract_examples docs/extract_examples.cpp)
foreach(doc hls generator scene ir-model gv-model banks report raster board bitgen)
  add_test(NAME docs.${doc}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_examples.sh $<TARGET_FILE:extract_examples>
            ${PROJECT_SOURCE_DIR}/docs/${doc}.md ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE_DIR:tailor-gen>:$<TARGET_FILE_DIR:tailor-ir>:$<TARGET_FILE_DIR:tailor-link>:$<TARGET_FILE_DIR:tailor-gv-reference>:$<TARGET_FILE_DIR:tailor-gv>:$<TARGET_FILE_DIR:tailor-render>:$<TARGET_FILE_DIR:gv_llvmpipe_bench> $<TARGET_FILE:tailor_tb> $<TARGET_FILE:tailor_cosim> $<TARGET_FILE:tailor_gen> $<TARGET_FILE:tailor_hls> -lfmt)
  set_tests_properties(docs.${doc} PROPERTIES LABELS unit)
endforeach()
# The flow's example is the iCEBreaker bitstream over three seeds with its sign-off and the
# benchmark (minutes of Yosys and nextpnr; the large-FPGA estimates are minutes more, which
# scripts/bench runs). COST: the longest test; ctest starts it first so the rest run beside it.
set_tests_properties(docs.bitgen PROPERTIES LABELS synth TIMEOUT 1800 COST 10000)

# ---- the iCEBreaker build: emitted board core inside the hand-written glue, in Verilator ----
tailor_emit(${GEN}/Vdisplay_board.v ${GEN}/Vdisplay_board_adapter.hpp Vdisplay_board tailor-gen-test display_board)
add_executable(board_sim_tests board/board_sim_test.cpp board/link_pty_test.cpp)
target_link_libraries(board_sim_tests PRIVATE tailor_host GTest::gtest_main util)
target_compile_definitions(board_sim_tests PRIVATE TAILOR_LINK="$<TARGET_FILE:tailor-link>")
add_dependencies(board_sim_tests tailor-link)
tailor_verilated_model(board_sim_tests Vicebreaker_top "${GEN}/Vdisplay_board.v;${PROJECT_SOURCE_DIR}/bitgen/icebreaker/icebreaker_top.v"
                       --top-module icebreaker_top)
gtest_discover_tests(board_sim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 60)

# The flow's sign-off refuses a DSP with every register bypassed, naming it, and passes a
# registered one (Yosys and nextpnr on two small designs).
add_test(NAME bitgen.signoff_refuses_a_combinational_dsp
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bitgen/check_routed_test.sh $<TARGET_FILE:tailor-bitgen> ${CMAKE_CURRENT_SOURCE_DIR}/bitgen
          ${CMAKE_CURRENT_BINARY_DIR}/check_routed)
set_tests_properties(bitgen.signoff_refuses_a_combinational_dsp PROPERTIES LABELS synth)


# Random blocks through every view, lint and Yosys (tests/genfuzz, docs/cosim.md).
add_subdirectory(genfuzz)

# ---- the package: installed into a prefix of its own, used by a project of its own ----
# examples/out_of_tree configures against the install alone (find_package(tailor)), builds
# and runs its tests: the block's values, its generator, its three-view co-simulation.
set(package_prefix ${CMAKE_CURRENT_BINARY_DIR}/package/prefix)
add_test(NAME package.install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/install.sh ${PROJECT_BINARY_DIR} ${package_prefix})
set_tests_properties(package.install PROPERTIES LABELS package FIXTURES_SETUP tailor_package)
add_test(NAME package.out_of_tree_example
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/out_of_tree.sh ${PROJECT_SOURCE_DIR}/examples/out_of_tree ${package_prefix}
          ${CMAKE_CURRENT_BINARY_DIR}/package/out_of_tree 2)
set_tests_properties(package.out_of_tree_example PROPERTIES LABELS package FIXTURES_REQUIRED tailor_package TIMEOUT 600)
# docs/getting-started.md's steps, against the same install (a project of its own, built).
add_test(NAME docs.getting-started
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_doc_examples.sh $<TARGET_FILE:extract_examples>
          ${PROJECT_SOURCE_DIR}/docs/getting-started.md ${CMAKE_CXX_COMPILER} ${PROJECT_SOURCE_DIR} $<TARGET_FILE_DIR:tailor-gen>)
set_tests_properties(docs.getting-started PROPERTIES LABELS package FIXTURES_REQUIRED tailor_package TIMEOUT 600
                     ENVIRONMENT "TAILOR_PREFIX=${package_prefix}")

# The colour rasteriser (gv) in every view: cycle model, Verilated RTL, netlist on a sample.
add_executable(gv_top_cosim_tests cosim/gv_top_cosim_test.cpp)
target_link_libraries(gv_top_cosim_tests PRIVATE tailor_host tailor_tb tailor_raster tailor_tops GTest::gtest_main)
# The Verilated top is tailor-gv's (built once).
target_link_libraries(gv_top_cosim_tests PRIVATE Vcolour_raster_gv Vcolour_raster_gv32 tailor_verilated)
target_include_directories(gv_top_cosim_tests PRIVATE ${PROJECT_BINARY_DIR}/apps/gv/gen)
add_dependencies(gv_top_cosim_tests Vcolour_raster_gv_verilated Vcolour_raster_gv32_verilated tailor_gv_app)
target_compile_definitions(gv_top_cosim_tests PRIVATE TAILOR_GV_TOP_RTL=1)
gtest_discover_tests(gv_top_cosim_tests PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 60)

# The one main program: its configurations, picked by name or by the scene's pipeline.
add_test(NAME render.lists_every_configuration
  COMMAND sh -c "$<TARGET_FILE:tailor-render> --list | grep -q '^  ir ' && $<TARGET_FILE:tailor-render> --list | grep -q '^  gv ' && $<TARGET_FILE:tailor-render> --list | grep -q '^  gv32 '")
add_test(NAME render.gv_scene_picks_gv
  COMMAND sh -c "$<TARGET_FILE:tailor-render> ${PROJECT_SOURCE_DIR}/scenes/gv_plot.scene --first 59 --frames 1 --no-cycle-model --no-frames -o render_gv | grep -q 'every view drew every frame bit for bit'"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# gv32, the same scene at 8 bits a channel: the C-sim and the Verilated RTL the same frame, at
# least 50 dB against the reference (56 to 62 dB measured on the plot's frames).
add_test(NAME render.gv32_renders_the_gv_scene
  COMMAND sh -c "$<TARGET_FILE:tailor-render> --config gv32 ${PROJECT_SOURCE_DIR}/scenes/gv_plot.scene --first 31 --frames 1 --no-cycle-model --no-frames --psnr-bar 50 -o render_gv32 | grep -q 'every view drew every frame bit for bit' && grep -q '\"configuration\": \"gv32\"' render_gv32/report.json")
add_test(NAME render.unknown_configuration_is_refused
  COMMAND sh -c "$<TARGET_FILE:tailor-render> --config nonesuch 2>&1 | grep -q \"no configuration named 'nonesuch'\"")
set_tests_properties(render.lists_every_configuration render.gv_scene_picks_gv render.gv32_renders_the_gv_scene
                     render.unknown_configuration_is_refused PROPERTIES LABELS unit)
# GL programs through OSMesa: llvmpipe, softpipe and our libOSMesa.so.8 compared image by image
# (label gl); and the rasterisation-rule experiments (docs/gl-rules.md).
add_subdirectory(gl)
