# The infrared configuration's job and main program (a library, for tailor-ir and
# tailor-render). Its RTL views are the tops emitted at build time and Verilated.
set(IR_GEN ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(TAILOR_IR_GEN ${IR_GEN} PARENT_SCOPE)
add_library(tailor_ir_app STATIC ir_main.cpp ir_job.cpp frame_record.cpp)
target_link_libraries(tailor_ir_app PUBLIC tailor_host tailor_reference tailor_tb tailor_raster tailor_tops nlohmann_json::nlohmann_json CLI11::CLI11)
target_include_directories(tailor_ir_app PRIVATE ${IR_GEN})
foreach(top raster_ir raster_ir_serial)
  tailor_emit(${IR_GEN}/V${top}.v ${IR_GEN}/V${top}_adapter.hpp V${top} tailor-gen ${top})
  target_sources(tailor_ir_app PRIVATE ${IR_GEN}/V${top}_adapter.hpp)
  # Position-independent: the GL driver's libOSMesa.so.8 (gl/) links the parallel top for its
  # ir configuration's rtl view.
  tailor_verilated_model(tailor_ir_app V${top} ${IR_GEN}/V${top}.v -CFLAGS -fPIC)
endforeach()
# The Verilated models are imported archives: whoever links the app links them too.
target_link_libraries(tailor_ir_app INTERFACE Vraster_ir Vraster_ir_serial tailor_verilated)
add_executable(tailor-ir tailor_ir.cpp)
target_link_libraries(tailor-ir PRIVATE tailor_ir_app)
