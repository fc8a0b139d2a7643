# Rasterisation-rule experiments (docs/gl-rules.md): built, not tests; each prints its findings,
# e.g. `GALLIUM_DRIVER=llvmpipe LP_NUM_THREADS=0 build/tests/gl/experiments/exp_coverage`.
foreach(experiment exp_coverage exp_decomposition exp_points_lines exp_depth)
  add_executable(${experiment} ${experiment}.c)
  set_target_properties(${experiment} PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
  target_link_libraries(${experiment} PRIVATE PkgConfig::GL_TEST_OSMESA m)
endforeach()
