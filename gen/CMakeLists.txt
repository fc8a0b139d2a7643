# The generator's command line as a library (tailor::gen): tailor-gen and a user's own generator
# call tailor::gen::main with their block catalogue.
add_library(tailor_gen main.cpp)
add_library(tailor::gen ALIAS tailor_gen)
set_target_properties(tailor_gen PROPERTIES EXPORT_NAME gen)
# CLI11 is header-only and used inside main.cpp alone: a user of the package does not need it.
target_link_libraries(tailor_gen PUBLIC tailor_hls PRIVATE $<BUILD_INTERFACE:CLI11::CLI11>)
