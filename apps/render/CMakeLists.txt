# tailor-render: one main program for every registered configuration (configurations.cpp).
add_executable(tailor-render tailor_render.cpp configurations.cpp)
target_link_libraries(tailor-render PRIVATE tailor_ir_app tailor_gv_app)
