# The geometric-visualisation configuration's job and main program (a library, for tailor-gv
# and tailor-render). Its RTL view is the top emitted at build time and Verilated (the
# co-simulation tests link the same model).
set(GV_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(TAILOR_GV_GEN ${GV_GEN} PARENT_SCOPE)
add_library(tailor_gv_app STATIC gv_main.cpp gv_job.cpp)
target_link_libraries(tailor_gv_app PUBLIC tailor_host tailor_reference tailor_tb tailor_raster tailor_tops nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(tailor_gv_app PRIVATE ${GV_GEN})
tailor_emit(${GV_GEN}/Vcolour_raster_gv.v ${GV_GEN}/Vcolour_raster_gv_adapter.hpp Vcolour_raster_gv tailor-gen colour_raster_gv)
target_sources(tailor_gv_app PRIVATE ${GV_GEN}/Vcolour_raster_gv_adapter.hpp)
# Position-independent, as the libraries below it: the GL driver's libOSMesa.so.8 (gl/) links
# the same model for its rtl view.
tailor_verilated_model(tailor_gv_app Vcolour_raster_gv ${GV_GEN}/Vcolour_raster_gv.v -CFLAGS -fPIC)
target_link_libraries(tailor_gv_app INTERFACE Vcolour_raster_gv tailor_verilated)
# gv32 (8 bits a channel, 24-bit depth): the GL driver's rtl view of it.
tailor_emit(${GV_GEN}/Vcolour_raster_gv32.v ${GV_GEN}/Vcolour_raster_gv32_adapter.hpp Vcolour_raster_gv32 tailor-gen colour_raster_gv32)
target_sources(tailor_gv_app PRIVATE ${GV_GEN}/Vcolour_raster_gv32_adapter.hpp)
tailor_verilated_model(tailor_gv_app Vcolour_raster_gv32 ${GV_GEN}/Vcolour_raster_gv32.v -CFLAGS -fPIC)
add_executable(tailor-gv tailor_gv.cpp)
target_link_libraries(tailor-gv PRIVATE tailor_gv_app)
