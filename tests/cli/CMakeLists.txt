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
  # plan on the committed curves: a pick for the beach, and a clear refusal of an unmeasured scene.
  add_test(NAME cli.breakwave-bake.plan COMMAND breakwave-bake plan data/scenes/beach.toml --scale 10 --distance 40
           --resolution 1080 WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.breakwave-bake.plan PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "bake: .*--preset.*lod.decimation_tolerance = .*lod.thinning_distance")
  add_test(NAME cli.breakwave-bake.plan_unmeasured_scene COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bake>;plan;harbour;--scale;1;--distance;5;--resolution;720"
    "-DEXPECT=no measured curves for scene \"harbour\"" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_failure.cmake)
  set_tests_properties(cli.breakwave-bake.plan_unmeasured_scene PROPERTIES LABELS unit)
endif()
if(TARGET breakwave-play)
  breakwave_cli_checks(breakwave-play x.bwave)
  breakwave_cli_checks(breakwave-bench x.bwave)
endif()
