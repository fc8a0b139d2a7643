# Installs the package tailor (cmake --install): tailor::hls, tailor::cosim, tailor::gen and
# tailor::verilated (the Verilator runtime, built), their headers under include/tailor, and
# tailor_add_block() (TailorBlock.cmake) for find_package(tailor). Nothing of the rasteriser.
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)

set(TAILOR_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tailor)
install(TARGETS tailor_hls tailor_cosim tailor_gen tailor_verilated EXPORT tailorTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT tailorTargets NAMESPACE tailor:: DESTINATION ${TAILOR_PACKAGE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/hls/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tailor/hls FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_SOURCE_DIR}/tb/cosim.hpp ${PROJECT_SOURCE_DIR}/tb/cosim_main.hpp ${PROJECT_SOURCE_DIR}/tb/port_index.hpp
              ${PROJECT_SOURCE_DIR}/tb/rtl_view.hpp ${PROJECT_SOURCE_DIR}/tb/streams.hpp ${PROJECT_SOURCE_DIR}/tb/view.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tailor/tb)
install(FILES ${PROJECT_SOURCE_DIR}/gen/main.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/tailor/gen)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/TailorVerilator.cmake ${PROJECT_SOURCE_DIR}/cmake/TailorBlock.cmake
              ${PROJECT_SOURCE_DIR}/cmake/tailor_block_gen.cpp.in ${PROJECT_SOURCE_DIR}/cmake/tailor_block_cosim.cpp.in
        DESTINATION ${TAILOR_PACKAGE_DIR})
install(PROGRAMS ${PROJECT_SOURCE_DIR}/cmake/quiet.sh DESTINATION ${TAILOR_PACKAGE_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/tailorConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/package/tailorConfig.cmake INSTALL_DESTINATION ${TAILOR_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/tailorConfigVersion.cmake VERSION 0.1.0
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/tailorConfig.cmake ${PROJECT_BINARY_DIR}/package/tailorConfigVersion.cmake
        DESTINATION ${TAILOR_PACKAGE_DIR})
