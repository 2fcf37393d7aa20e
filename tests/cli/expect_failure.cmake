# Runs CMD (a ;-list) and passes only if it exits non-zero and its output matches EXPECT.
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "expected a non-zero exit from ${CMD}, got 0\n${out}${err}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT}")
  message(FATAL_ERROR "output of ${CMD} does not match '${EXPECT}':\n${out}${err}")
endif()
