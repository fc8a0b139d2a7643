# Tailor: customised graphics pipelines for FPGAs, written once in C++.
cmake_minimum_required(VERSION 3.25)
project(tailor LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# GNU extensions: unsigned __int128 is an integral type in gnu++20.
set(CMAKE_CXX_EXTENSIONS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# -Wno-parentheses: in datapath code `!valid & ready` is the bit-level idiom on 1-bit types
# (`!` is a one-bit not there), which GCC's warning takes for a mistaken `&&`.
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -Wno-parentheses)

# A second configuration of the C++ only, no Verilated models, under ASan and UBSan: the unit
# tests and the fuzzers (cmake/TailorSanitize.cmake; scripts/test builds it in build-sanitize).
option(TAILOR_SANITIZE "Build the unit tests and fuzzers only, with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
# The generator's catalogues only trace each block once: -O1 compiles them in half the time.
set(TAILOR_CATALOGUE_OPTIMISATION -O1)
if(TAILOR_SANITIZE)
  include(TailorSanitize)
endif()

# The HLS core, the co-simulation harness and the generator's command line are a package of
# their own (docs/getting-started.md): another project gets them with find_package(tailor) from
# an install, or with add_subdirectory, which builds that part alone (TAILOR_CORE_ONLY).
if(PROJECT_IS_TOP_LEVEL)
  set(TAILOR_CORE_ONLY OFF)
else()
  set(TAILOR_CORE_ONLY ON)
endif()

find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
if(NOT TAILOR_SANITIZE)
  find_package(verilator REQUIRED HINTS /usr/share/verilator)
  include(TailorBlock)
endif()

add_subdirectory(hls)
add_subdirectory(tb)
add_subdirectory(gen)
if(NOT TAILOR_SANITIZE)
  include(TailorPackage)
endif()
if(TAILOR_CORE_ONLY)
  return()
endif()

find_package(nlohmann_json REQUIRED)
find_package(GTest REQUIRED)
if(NOT TAILOR_SANITIZE)
  find_package(benchmark REQUIRED)
endif()

enable_testing()

add_subdirectory(examples)
add_subdirectory(raster)
add_subdirectory(board)
add_subdirectory(host)
add_subdirectory(reference)
if(TAILOR_SANITIZE)
  add_subdirectory(tools EXCLUDE_FROM_ALL)  # the block catalogue, for the generator's fuzzer
  add_subdirectory(tests)
  return()
endif()
add_subdirectory(tools)
add_subdirectory(apps/ir)
add_subdirectory(apps/link)
add_subdirectory(apps/gv)
add_subdirectory(apps/render)
add_subdirectory(gl)
add_subdirectory(tests)
add_subdirectory(bench)
