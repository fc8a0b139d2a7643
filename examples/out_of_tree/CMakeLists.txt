# A project of one's own on the installed package: a run-length encoder, its unit test, its
# generator, and its three-view co-simulation (docs/getting-started.md).
cmake_minimum_required(VERSION 3.25)
project(rle_example LANGUAGES CXX)

find_package(tailor REQUIRED)
enable_testing()

# The encoder's values in the cycle model.
add_executable(rle_encoder_test rle_encoder_test.cpp)
target_link_libraries(rle_encoder_test PRIVATE tailor::hls)
add_test(NAME rle_encoder.values COMMAND rle_encoder_test)

# The project's own generator: `rle-gen list`, `rle-gen emit rle_encoder -p max_count=15`.
add_executable(rle-gen rle_gen.cpp)
target_link_libraries(rle-gen PRIVATE tailor::gen)
add_test(NAME rle_gen.emit
         COMMAND ${CMAKE_COMMAND} -DGEN=$<TARGET_FILE:rle-gen> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rle_gen_emit
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_gen.cmake)

# The Verilog, the Verilated model, the adapter and the test rle_encoder.cosim: cycle model,
# netlist interpreter and Verilated RTL in lockstep, with runs of at most 3 so that every
# case (a run ends on a different byte, on the limit, on a packet's end) comes up often.
tailor_add_block(rle_encoder HEADER rle_encoder.hpp TYPE rle::encoder ARGS 3 CYCLES 20000
                 VALID_PROBABILITY 0.8 READY_PROBABILITY 0.6)
