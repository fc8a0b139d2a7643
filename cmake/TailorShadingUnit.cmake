# Shading units of a user's own (docs/raster.md, "Writing a shading unit of your own"): one call
# registers a configuration with its unit, for the generator and for the tests.
#
#   tailor_shading_unit(<name> HEADER <file> [CONFIG <type>])
#
# <name> is the configuration's name (C::name), <file> the header that defines its unit and
# its configuration type, <type> that type (default tailor::examples::<name>_config). The
# configuration is the infrared one with a shading unit of its own (its tests render the
# fly-by through the infrared host code). The calls are collected in a global property;
# tailor_shading_units_register(<target>) compiles their registration into a target, and
# tailor_shading_unit_tests(<name> ...) makes each one's tests.
function(tailor_shading_unit name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "HEADER;CONFIG" "")
  if(NOT name MATCHES "^[a-z_][a-z0-9_]*$")
    message(FATAL_ERROR "tailor_shading_unit: the name '${name}' must be a lower-case C identifier (it names the configuration's blocks)")
  endif()
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "tailor_shading_unit(${name}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_HEADER)
    message(FATAL_ERROR "tailor_shading_unit(${name}): HEADER is required")
  endif()
  get_filename_component(header ${arg_HEADER} ABSOLUTE)
  if(NOT EXISTS ${header})
    message(FATAL_ERROR "tailor_shading_unit(${name}): HEADER ${arg_HEADER} does not exist")
  endif()
  if(NOT arg_CONFIG)
    set(arg_CONFIG tailor::examples::${name}_config)
  endif()
  get_property(known GLOBAL PROPERTY TAILOR_SHADING_UNITS)
  if(name IN_LIST known)
    message(FATAL_ERROR "tailor_shading_unit(${name}): registered twice")
  endif()
  file(RELATIVE_PATH include ${PROJECT_SOURCE_DIR} ${header})
  set_property(GLOBAL APPEND PROPERTY TAILOR_SHADING_UNITS ${name})
  set_property(GLOBAL PROPERTY TAILOR_SHADING_UNIT_${name}_HEADER ${include})
  set_property(GLOBAL PROPERTY TAILOR_SHADING_UNIT_${name}_CONFIG ${arg_CONFIG})
endfunction()

# Writes tailor::register_shading_units(hls::registry&) (tools/catalogue.hpp), which registers
# every unit (raster/register_shading_unit.hpp), and compiles it into <target>.
function(tailor_shading_units_register target)
  get_property(units GLOBAL PROPERTY TAILOR_SHADING_UNITS)
  set(includes "")
  set(calls "")
  foreach(name IN LISTS units)
    get_property(header GLOBAL PROPERTY TAILOR_SHADING_UNIT_${name}_HEADER)
    get_property(config GLOBAL PROPERTY TAILOR_SHADING_UNIT_${name}_CONFIG)
    string(APPEND includes "#include \"${header}\"\n")
    string(APPEND calls "  static_assert(std::string_view(${config}::name) == \"${name}\",\n"
                        "                \"tailor_shading_unit(${name}): the configuration ${config} is not called ${name}\");\n"
                        "  raster::register_shading_unit<${config}>(r, \"${header}\");\n")
  endforeach()
  set(source ${CMAKE_CURRENT_BINARY_DIR}/shading_units.cpp)
  file(GENERATE OUTPUT ${source} CONTENT
"// Written by tailor_shading_units_register() (cmake/TailorShadingUnit.cmake) from the
// tailor_shading_unit() calls: the configurations with a shading unit of their own.
#include <string_view>

#include \"raster/register_shading_unit.hpp\"
#include \"tools/catalogue.hpp\"
${includes}
namespace tailor {

void register_shading_units([[maybe_unused]] hls::registry& r) {
${calls}}

}  // namespace tailor
")
  target_sources(${target} PRIVATE ${source})
endfunction()

# tailor_shading_unit_tests(<name> GENERATOR <target> GEN_DIR <dir> SOURCE <test.cpp>): the tests
# of a registered unit, in <name>_cosim_tests, ctest tests <name>.* (label cosim): the unit
# alone in three views on every count and on random streams, the fill in the cycle model and
# the netlist, and a fly-by frame through the C-sim and the top's cycle model, netlist and
# Verilated RTL (the unit's and the top's Verilog emitted by GENERATOR into GEN_DIR, and
# Verilated); and that Verilog through lint and Yosys (<name>.verilog_*, label synth).
function(tailor_shading_unit_tests name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "GENERATOR;GEN_DIR;SOURCE" "")
  get_property(header GLOBAL PROPERTY TAILOR_SHADING_UNIT_${name}_HEADER)
  get_property(config GLOBAL PROPERTY TAILOR_SHADING_UNIT_${name}_CONFIG)
  set(exe ${name}_cosim_tests)
  add_executable(${exe} ${arg_SOURCE})
  target_link_libraries(${exe} PRIVATE tailor_host tailor_tb tailor_raster tailor_tops GTest::gtest_main)
  target_include_directories(${exe} PRIVATE ${arg_GEN_DIR} ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${exe} PRIVATE
    TAILOR_SHADING_UNIT_HEADER="${header}" TAILOR_SHADING_UNIT_CONFIG=${config} TAILOR_SHADING_UNIT_NAME="${name}"
    TAILOR_SHADING_UNIT_ADAPTER=Vshading_unit_${name}_adapter TAILOR_SHADING_UNIT_ADAPTER_HEADER="Vshading_unit_${name}_adapter.hpp"
    TAILOR_SHADED_TOP_ADAPTER=Vraster_${name}_adapter TAILOR_SHADED_TOP_ADAPTER_HEADER="Vraster_${name}_adapter.hpp"
    TAILOR_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  foreach(block shading_unit_${name} raster_${name})
    tailor_emit(${arg_GEN_DIR}/V${block}.v ${arg_GEN_DIR}/V${block}_adapter.hpp V${block} ${arg_GENERATOR} ${block})
    target_sources(${exe} PRIVATE ${arg_GEN_DIR}/V${block}_adapter.hpp)
    tailor_verilated_model(${exe} V${block} ${arg_GEN_DIR}/V${block}.v)
  endforeach()
  gtest_discover_tests(${exe} TEST_PREFIX ${name}. PROPERTIES LABELS cosim DISCOVERY_TIMEOUT 120)
  # The emitted Verilog: the unit's modules lint-clean under -Wall and through Yosys, the top's
  # lint-clean (its other modules are the infrared ones', which rtl.* synthesise).
  foreach(test shading_unit top)
    set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name}_verilog_${test})
    if(test STREQUAL "shading_unit")
      set(block shading_unit_${name})
      set(check "'${PROJECT_SOURCE_DIR}/scripts/check-verilog' \"$v\"")
    else()
      set(block raster_${name})
      set(check "verilator --lint-only -Wall -y '${dir}' \"$v\"")
    endif()
    add_test(NAME ${name}.verilog_${test}
      COMMAND sh -c "rm -rf '${dir}' && '$<TARGET_FILE:${arg_GENERATOR}>' emit ${block} -o '${dir}' > /dev/null && for v in '${dir}'/*.v; do ${check} || exit 1; done")
    set_tests_properties(${name}.verilog_${test} PROPERTIES LABELS synth)
  endforeach()
endfunction()
