# tailor_add_block(): a user's block from its C++ header to a three-view co-simulation test.
#
#   tailor_add_block(<name> HEADER <file> TYPE <block template> [ARGS <c++ expression>...]
#                    [CYCLES n] [SEED n] [VALID_PROBABILITY p] [READY_PROBABILITY p] [LABELS ...])
#
# gives, in ${CMAKE_CURRENT_BINARY_DIR}/<name>/: the generator <name>_gen (tailor::gen::main
# over this one block, as `hls::trace<TYPE>(ARGS...)`), the emitted Verilog <name>.v (all
# modules, also in the variable <name>_VERILOG), the port adapter V<name>_adapter.hpp, the
# Verilated model V<name> with FST tracing, and the test executable <name>_cosim, run by the
# ctest test <name>.cosim (labels cosim and LABELS): the cycle model, the netlist interpreter
# and the Verilated RTL on random stream stimulus for CYCLES cycles (default 10000), every
# output compared every cycle; on a mismatch the RTL's waveform goes to <name>.fst beside it.
include(${CMAKE_CURRENT_LIST_DIR}/TailorVerilator.cmake)

function(tailor_add_block name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "HEADER;TYPE;CYCLES;SEED;VALID_PROBABILITY;READY_PROBABILITY" "ARGS;LABELS")
  if(NOT name MATCHES "^[A-Za-z_][A-Za-z0-9_]*$")
    message(FATAL_ERROR "tailor_add_block: the name '${name}' must be a C identifier (it names V${name}, the Verilated model)")
  endif()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tailor_add_block(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  foreach(field HEADER TYPE)
    if(NOT arg_${field})
      message(FATAL_ERROR "tailor_add_block(${name}): ${field} is required")
    endif()
  endforeach()
  get_filename_component(header ${arg_HEADER} ABSOLUTE)
  if(NOT EXISTS ${header})
    message(FATAL_ERROR "tailor_add_block(${name}): HEADER ${arg_HEADER} does not exist")
  endif()
  set(defaults CYCLES 10000 SEED 1 VALID_PROBABILITY 0.7 READY_PROBABILITY 0.7)
  while(defaults)
    list(POP_FRONT defaults field value)
    if(NOT DEFINED arg_${field})
      set(arg_${field} ${value})
    endif()
  endwhile()
  if(NOT arg_CYCLES MATCHES "^[1-9][0-9]*$" OR NOT arg_SEED MATCHES "^[0-9]+$")
    message(FATAL_ERROR "tailor_add_block(${name}): CYCLES must be a positive integer and SEED an integer, got '${arg_CYCLES}' and '${arg_SEED}'")
  endif()
  foreach(field VALID_PROBABILITY READY_PROBABILITY)
    if(NOT arg_${field} MATCHES "^(0|1|0?\\.[0-9]+|1\\.0*)$")
      message(FATAL_ERROR "tailor_add_block(${name}): ${field} must be a number from 0 to 1, got '${arg_${field}}'")
    endif()
  endforeach()

  # The values the templates below take.
  set(NAME ${name})
  set(TYPE ${arg_TYPE})
  set(HEADER ${header})
  file(RELATIVE_PATH SOURCE ${PROJECT_SOURCE_DIR} ${header})
  list(JOIN arg_ARGS ", " ARGS)
  set(MORE_ARGS "")
  if(arg_ARGS)
    set(MORE_ARGS ", ${ARGS}")
  endif()
  set(CYCLES ${arg_CYCLES})
  set(SEED ${arg_SEED})
  set(VALID_PROBABILITY ${arg_VALID_PROBABILITY})
  set(READY_PROBABILITY ${arg_READY_PROBABILITY})

  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  configure_file(${TAILOR_CMAKE_DIR}/tailor_block_gen.cpp.in ${dir}/${name}_gen.cpp @ONLY)
  add_executable(${name}_gen ${dir}/${name}_gen.cpp)
  target_link_libraries(${name}_gen PRIVATE tailor::gen)
  set_target_properties(${name}_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${dir})
  tailor_emit(${dir}/${name}.v ${dir}/V${name}_adapter.hpp V${name} ${name}_gen ${name})

  configure_file(${TAILOR_CMAKE_DIR}/tailor_block_cosim.cpp.in ${dir}/${name}_cosim.cpp @ONLY)
  add_executable(${name}_cosim ${dir}/${name}_cosim.cpp ${dir}/V${name}_adapter.hpp)
  target_include_directories(${name}_cosim PRIVATE ${dir})
  target_link_libraries(${name}_cosim PRIVATE tailor::cosim)
  set_target_properties(${name}_cosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${dir})
  tailor_verilated_model(${name}_cosim V${name} ${dir}/${name}.v)
  add_test(NAME ${name}.cosim COMMAND ${name}_cosim WORKING_DIRECTORY ${dir})
  set_tests_properties(${name}.cosim PROPERTIES LABELS "cosim;${arg_LABELS}")
  set(${name}_VERILOG ${dir}/${name}.v PARENT_SCOPE)
endfunction()
