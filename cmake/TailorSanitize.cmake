# The sanitizer configuration (-DTAILOR_SANITIZE=ON, scripts/test builds it in build-sanitize):
# the C++ only, no Verilated models, under AddressSanitizer and UndefinedBehaviorSanitizer,
# for the unit tests (label sanitize) and the fuzzers (label fuzz, tests/fuzz).
#
# float-cast-overflow is not part of GCC's -fsanitize=undefined, and a double beyond an
# integer's range is the bug that host geometry and quantisation can have. Errors abort
# (no recovery), so a report fails its test. _GLIBCXX_ASSERTIONS checks std::array and
# std::vector indexing, which ASan cannot see inside an object (the blocks' registers).
set(TAILOR_SANITIZE_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
add_compile_options(${TAILOR_SANITIZE_FLAGS} -fno-omit-frame-pointer -g1 -D_GLIBCXX_ASSERTIONS)
add_link_options(${TAILOR_SANITIZE_FLAGS})
# -O1, and asserts on: the build type's -O3 -DNDEBUG would cost more to compile than it saves.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL DEBUG)
  set(CMAKE_CXX_FLAGS_${config} "-O1")
endforeach()

# The generator's catalogues (every block traced, raster/catalogue.cpp and the like) at -O0:
# under the sanitizers -O1 compiles the raster catalogue alone in three and a half minutes,
# the longest job of the build; the fuzzers and tests run them once a block.
set(TAILOR_CATALOGUE_OPTIMISATION -O0)
