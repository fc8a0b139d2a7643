# Host software: scenes, primitives, geometry (transform, clip, project), lighting, images.
find_package(tinyobjloader REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
# OpenImageIO's config lists an opencv4 include folder that does not exist (toolchain.md).
get_target_property(oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER oiio_includes EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${oiio_includes}")

# The built-in scenes: builtin_<name>_text() returns scenes/<name>.scene.
set(builtin_scenes "")
foreach(SCENE_NAME ir_flyby gv_plot)
  file(READ ${PROJECT_SOURCE_DIR}/scenes/${SCENE_NAME}.scene SCENE_TEXT)
  configure_file(builtin_scene.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_${SCENE_NAME}.cpp @ONLY)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/${SCENE_NAME}.scene)
  list(APPEND builtin_scenes ${CMAKE_CURRENT_BINARY_DIR}/builtin_${SCENE_NAME}.cpp)
endforeach()

add_library(tailor_host
  scene.cpp
  primitives.cpp
  geometry.cpp
  lighting.cpp
  gv_geometry.cpp
  gv_to_fixed.cpp
  image.cpp
  to_fixed.cpp
  link.cpp
  render_frame.cpp
  fill_commands.cpp
  ${builtin_scenes}
)
target_include_directories(tailor_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tailor_host PUBLIC tailor_hls fmt::fmt OpenImageIO::OpenImageIO tinyobjloader::tinyobjloader)
