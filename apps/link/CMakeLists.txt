# tailor-link: the host program of the iCEBreaker build's UART link (docs/board.md).
add_executable(tailor-link main.cpp)
target_link_libraries(tailor-link PRIVATE tailor_host CLI11::CLI11)
