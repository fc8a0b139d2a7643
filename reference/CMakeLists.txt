# The independent floating-point reference renderer.
add_library(tailor_reference reference.cpp)
target_link_libraries(tailor_reference PUBLIC tailor_host)
