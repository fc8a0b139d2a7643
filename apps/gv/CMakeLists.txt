# tailor-gv: the geometric-visualisation job. Its RTL view is the top emitted at build time
# and Verilated (the co-simulation tests link the same model).
set(GV_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
add_executable(tailor-gv main.cpp gv_job.cpp)
target_link_libraries(tailor-gv PRIVATE tailor_host tailor_reference tailor_tb tailor_raster nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(tailor-gv PRIVATE ${GV_GEN})
tailor_emit(${GV_GEN}/Vcolour_raster_gv.v ${GV_GEN}/Vcolour_raster_gv_adapter.hpp Vcolour_raster_gv tailor-gen colour_raster_gv)
target_sources(tailor-gv PRIVATE ${GV_GEN}/Vcolour_raster_gv_adapter.hpp)
tailor_verilated_model(tailor-gv Vcolour_raster_gv ${GV_GEN}/Vcolour_raster_gv.v)
