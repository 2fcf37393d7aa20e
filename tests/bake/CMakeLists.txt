# breakwave-bake bake: the bake job (unit, on a tiny scene) and the CLI around it.
if(NOT TARGET breakwave::bake)
  return()
endif()
breakwave_test(test_bake_job
  SOURCES bake_job_test.cpp scene_design_test.cpp
  LIBS breakwave::bake
  LABELS unit)

# The planner's pick logic on a small curves file (trade_plan.hpp).
breakwave_test(test_trade_plan
  SOURCES plan_test.cpp
  LIBS breakwave::bake
  LABELS unit)

# The planner's runtime picks on a short default beach bake: surface error in pixels under
# the tolerance (about 15-50 s of CPU for the bake).
breakwave_test(test_trade_plan_beach
  SOURCES plan_beach_test.cpp
  LIBS breakwave::bake breakwave_surface_error
  LABELS validation)

# The default beach as shipped (about a minute of CPU): overturning, splash candidates, the seam.
breakwave_test(test_beach_validation
  SOURCES beach_validation_test.cpp
  LIBS breakwave::bake breakwave_seam_jump
  LABELS validation)

if(TARGET breakwave-bake)
  breakwave_test(test_bake_cli
    SOURCES bake_cli_test.cpp
    LIBS breakwave::bake
    LABELS unit)
  add_dependencies(test_bake_cli breakwave-bake)

  # FIFOs, devices, huge files, hostile names and strings, memory limits (issue 15). Every
  # child has an alarm; the TIMEOUT is the second guard against a hang.
  breakwave_test(test_tool_safety
    SOURCES tool_safety_test.cpp
    LIBS breakwave_synthetic_asset breakwave::runtime
    LABELS unit TIMEOUT 120)
  add_dependencies(test_tool_safety breakwave-bake)
  if(TARGET breakwave-bench)
    target_compile_definitions(test_tool_safety PRIVATE BREAKWAVE_BENCH_TOOL="$<TARGET_FILE:breakwave-bench>")
    add_dependencies(test_tool_safety breakwave-bench)
  endif()
  add_library(breakwave_tool_run STATIC tool_run.cpp)
  target_compile_definitions(breakwave_tool_run PUBLIC BREAKWAVE_BAKE_TOOL="$<TARGET_FILE:breakwave-bake>")
  breakwave_warnings(breakwave_tool_run)
  target_link_libraries(test_bake_cli PRIVATE breakwave_tool_run)
  target_link_libraries(test_tool_safety PRIVATE breakwave_tool_run)
endif()

# seam_report: the loop seam of the beach and the wharf before and after the seam blend, on the
# stored outlines and the runtime's output surface (a measurement, not a test).
add_executable(seam_report seam_report.cpp)
target_link_libraries(seam_report PRIVATE breakwave::bake breakwave_seam_jump)
target_compile_definitions(seam_report PRIVATE BREAKWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
breakwave_warnings(seam_report)
