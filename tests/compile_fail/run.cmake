# Compiles SOURCE and passes only if compilation fails with EXPECT in the diagnostics.
execute_process(
  COMMAND ${CXX} -std=gnu++20 -fsyntax-only -I${INCLUDE} ${SOURCE}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SOURCE} compiled, but it must be rejected")
endif()
string(FIND "${err}" "${EXPECT}" where)
if(where EQUAL -1)
  message(FATAL_ERROR "${SOURCE} was rejected, but without the message '${EXPECT}':\n${err}")
endif()
message(STATUS "rejected with: ${EXPECT}")
