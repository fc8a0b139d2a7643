# The independent floating-point reference renderers: infrared and geometric visualisation.
add_library(tailor_reference reference.cpp gv_reference.cpp)
target_link_libraries(tailor_reference PUBLIC tailor_host)
