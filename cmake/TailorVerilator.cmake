# Verilated models from Verilog that the generator writes at build time.
#
# Verilator's own verilate() runs Verilator at configure time, before our generator exists;
# here Verilator runs at build time (--cc --build) and each model is a static archive. The
# Verilator runtime is compiled once (tailor::verilated) and shared by every model; the
# installed package carries it, built, so a user's project includes this file without it.
# Every model is traced (--trace-fst, VM_TRACE_FST): rtl_view writes an FST on a mismatch.

find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_program(VERILATOR_EXECUTABLE verilator REQUIRED)
# quiet.sh sits beside this file, in the source tree or the installed package; the functions
# below run in the caller's directory, so the path is kept where every scope sees it.
set(TAILOR_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "Tailor's CMake helpers")

if(NOT TARGET tailor::verilated)
set(TAILOR_VERILATOR_INCLUDE /usr/share/verilator/include)
if(DEFINED verilator_DIR AND EXISTS "${verilator_DIR}/include/verilated.cpp")
  set(TAILOR_VERILATOR_INCLUDE "${verilator_DIR}/include")
endif()

add_library(tailor_verilated STATIC
  ${TAILOR_VERILATOR_INCLUDE}/verilated.cpp
  ${TAILOR_VERILATOR_INCLUDE}/verilated_threads.cpp
  ${TAILOR_VERILATOR_INCLUDE}/verilated_fst_c.cpp)
target_include_directories(tailor_verilated SYSTEM PUBLIC ${TAILOR_VERILATOR_INCLUDE} ${TAILOR_VERILATOR_INCLUDE}/vltstd)
target_compile_definitions(tailor_verilated PUBLIC VM_COVERAGE=0 VM_SC=0 VM_TRACE=1 VM_TRACE_FST=1 VM_TRACE_VCD=0)
target_compile_options(tailor_verilated PRIVATE -w -faligned-new)
target_link_libraries(tailor_verilated PUBLIC ZLIB::ZLIB Threads::Threads)
set_target_properties(tailor_verilated PROPERTIES EXPORT_NAME verilated)
add_library(tailor::verilated ALIAS tailor_verilated)
endif()

# tailor_verilated_model(<target> <prefix> <verilog files> [verilator options...]): links the
# Verilated model <prefix> of <verilog files> (a list; they may be generated) into <target>;
# its header is <prefix>.h.
# The model's C++ goes through ccache when there is one (Verilator's OBJCACHE).
find_program(TAILOR_CCACHE ccache)
set(makeflags "OPT_FAST=-O2 OPT_SLOW=-O0")
if(TAILOR_CCACHE)
  string(APPEND makeflags " OBJCACHE=${TAILOR_CCACHE}")
endif()
set(TAILOR_VERILATOR_MAKEFLAGS "${makeflags}" CACHE INTERNAL "make flags of the Verilated models")
function(tailor_verilated_model target prefix verilog)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/verilated/${prefix})
  file(MAKE_DIRECTORY ${dir})
  add_custom_command(
    OUTPUT ${dir}/${prefix}__ALL.a
    COMMAND ${TAILOR_CMAKE_DIR}/quiet.sh ${dir}/verilator.log
            ${VERILATOR_EXECUTABLE} --cc --build -j 2 --trace-fst --prefix ${prefix} --Mdir ${dir}
            -MAKEFLAGS ${TAILOR_VERILATOR_MAKEFLAGS} ${ARGN} ${verilog}
    DEPENDS ${verilog}
    COMMENT "Verilating ${prefix}"
    VERBATIM)
  add_custom_target(${prefix}_verilated DEPENDS ${dir}/${prefix}__ALL.a)
  add_library(${prefix} STATIC IMPORTED GLOBAL)
  set_target_properties(${prefix} PROPERTIES
    IMPORTED_LOCATION ${dir}/${prefix}__ALL.a
    INTERFACE_INCLUDE_DIRECTORIES ${dir})
  add_dependencies(${target} ${prefix}_verilated)
  target_link_libraries(${target} PRIVATE ${prefix} tailor::verilated)
endfunction()

# tailor_emit(<output .v> <adapter .hpp> <model prefix> <generator target> <block> [-p k=v ...])
# runs the generator at build time: all modules of the block in one file, plus the port adapter.
# The generator leaves unchanged files alone, and a command with byproducts gets Ninja's
# restat, so a rebuilt generator that emits the same Verilog does not Verilate it again.
function(tailor_emit verilog adapter prefix generator block)
  add_custom_command(
    OUTPUT ${verilog} ${adapter}
    BYPRODUCTS ${verilog}.stamp
    COMMAND ${generator} emit ${block} ${ARGN} --single-file ${verilog} --adapter ${adapter} --model-class ${prefix}
    COMMAND ${CMAKE_COMMAND} -E touch ${verilog}.stamp
    DEPENDS ${generator}
    COMMENT "Emitting ${block} ${ARGN}"
    VERBATIM)
endfunction()
