# The independent floating-point reference renderers: infrared and geometric visualisation.
add_library(tailor_reference reference.cpp gv_reference.cpp)
target_link_libraries(tailor_reference PUBLIC tailor_host)
# Mesa's llvmpipe through OSMesa drawing the gv window triangles: what the C-sim's speed is
# measured against (bench/gv_llvmpipe_bench). Not in the sanitizer configuration: it has no
# benchmarks, and Mesa's code is not what that configuration checks.
if(NOT TAILOR_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
  add_library(tailor_mesa_reference osmesa_renderer.cpp)
  target_link_libraries(tailor_mesa_reference PUBLIC tailor_host PRIVATE PkgConfig::OSMESA)
endif()
