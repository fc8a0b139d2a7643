# gl_fps: an OSMesa program's frames per second, built against the system's Mesa and run on
# llvmpipe and on our libOSMesa.so.8 side by side by gl_fps.sh (scripts/bench).
enable_language(C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(GL_FPS_OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(gl_fps gl_fps.c)
set_target_properties(gl_fps PROPERTIES C_STANDARD 11)
target_compile_options(gl_fps PRIVATE -O2)
target_link_libraries(gl_fps PRIVATE PkgConfig::GL_FPS_OSMESA m)
add_dependencies(gl_fps tailor_osmesa)
