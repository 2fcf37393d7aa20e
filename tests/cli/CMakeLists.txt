# Every executable answers --help and refuses unknown arguments with a clear message
# and a non-zero exit.
function(breakwave_cli_checks tool)
  add_test(NAME cli.${tool}.help COMMAND ${tool} --help)
  set_tests_properties(cli.${tool}.help PROPERTIES PASS_REGULAR_EXPRESSION "Usage" LABELS unit)
  add_test(NAME cli.${tool}.unknown_argument COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:${tool}>;${ARGN};--no-such-flag" "-DEXPECT=no-such-flag"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(cli.${tool}.unknown_argument PROPERTIES LABELS unit)
endfunction()

if(TARGET breakwave-bake)
  breakwave_cli_checks(breakwave-bake info x.bwave)
endif()
if(TARGET breakwave-play)
  breakwave_cli_checks(breakwave-play x.bwave)
  breakwave_cli_checks(breakwave-bench x.bwave)
endif()
