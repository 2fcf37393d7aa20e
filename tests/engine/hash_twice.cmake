# Runs CMD twice and checks that both print the same "surface hash H" and that H is EXPECT_HASH:
# the built surface is bit-identical between runs and to the committed value.
# When a change is meant to alter the surface (the runtime's tiling, smoothing, spray, foam,
# the synthetic asset), rerun the command printed on failure and commit its hash as
# EXPECT_HASH in tests/engine/CMakeLists.txt, saying in the commit why the surface changed.
set(hashes "")
foreach(run 1 2)
  execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "run ${run} failed (${rc}): ${err}")
  endif()
  string(REGEX MATCH "surface hash ([0-9a-f]+)" found "${out}")
  if(NOT found)
    message(FATAL_ERROR "run ${run}: no 'surface hash' in the output:\n${out}")
  endif()
  list(APPEND hashes ${CMAKE_MATCH_1})
endforeach()
list(GET hashes 0 first)
list(GET hashes 1 second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "two runs disagree: ${first} and ${second}")
endif()
if(NOT first STREQUAL EXPECT_HASH)
  string(REPLACE ";" " " shown "${CMD}")
  message(FATAL_ERROR "surface hash ${first}, committed ${EXPECT_HASH}. If the surface is meant to change, "
                      "check the pictures, then commit the new value (command: ${shown})")
endif()
message(STATUS "surface hash ${first} in both runs")
