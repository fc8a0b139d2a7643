# libOSMesa.so.8: Tailor's OpenGL 1.1 front end with Mesa's OSMesa interface (docs/gl.md). It
# takes the place of Mesa's library for an unchanged OSMesa program (LD_LIBRARY_PATH, or
# LD_PRELOAD beside the system's libGL), and draws through the configuration TAILOR_CONFIG names
# (gv or ir) in the view TAILOR_VIEW names.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GL_HEADERS REQUIRED IMPORTED_TARGET osmesa)

# The static libraries it is made of are position-independent (harmless for the programs
# that link them too).
set_target_properties(tailor_hls tailor_host tailor_raster tailor_tops tailor_cosim tailor_tb tailor_verilated
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Every GL entry point of Mesa 22's libOSMesa.so.8 that the subset does not define, as a
# weak stub, and the table for OSMesaGetProcAddress.
set(stubs ${CMAKE_CURRENT_BINARY_DIR}/gl_stubs.cpp)
add_custom_command(
  OUTPUT ${stubs}
  COMMAND ${CMAKE_COMMAND} -DSYMBOLS=${CMAKE_CURRENT_SOURCE_DIR}/mesa_symbols.txt -DOUTPUT=${stubs}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesa_symbols.txt ${CMAKE_CURRENT_SOURCE_DIR}/make_stubs.cmake
  COMMENT "Writing the GL entry points outside the subset"
  VERBATIM)

add_library(tailor_osmesa SHARED
  osmesa.cpp context.cpp framebuffer.cpp queries.cpp pipeline.cpp driver.cpp texture_cache.cpp links.cpp gv_links.cpp
  ir_links.cpp
  api_state.cpp api_transform.cpp api_vertex.cpp api_arrays.cpp api_lighting.cpp api_texture.cpp api_lists.cpp
  ${stubs})
target_include_directories(tailor_osmesa PRIVATE ${TAILOR_GV_GEN} ${TAILOR_IR_GEN})
# Mesa's headers only (GL/gl.h, GL/osmesa.h): the library is linked against nothing of Mesa's.
target_include_directories(tailor_osmesa SYSTEM PRIVATE ${GL_HEADERS_INCLUDE_DIRS})
target_link_libraries(tailor_osmesa PRIVATE tailor_host tailor_tb tailor_raster tailor_tops Vcolour_raster_gv Vcolour_raster_gv32 Vraster_ir tailor::verilated
                      nlohmann_json::nlohmann_json)
add_dependencies(tailor_osmesa Vcolour_raster_gv_verilated Vcolour_raster_gv32_verilated tailor_gv_app Vraster_ir_verilated)
set_target_properties(tailor_osmesa PROPERTIES
  OUTPUT_NAME OSMesa
  VERSION 8.0.0
  SOVERSION 8
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(tailor_osmesa PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map -Wl,--as-needed
                    -Wl,--no-undefined)
set_property(TARGET tailor_osmesa APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
