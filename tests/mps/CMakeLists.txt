# MPS solver: unit tests (fast, also run under ASan with `ctest -L unit`) and validation
# tests against experiment and theory (label validation, Release only in practice).
if(NOT TARGET breakwave::bake)
  return()
endif()

breakwave_test(mps_unit_tests
  SOURCES kernel_test.cpp neighbour_grid_test.cpp wall_motion_test.cpp scene_test.cpp
          snapshot_writer_test.cpp solver_test.cpp hydrostatic_first_step_test.cpp pressure_solver_test.cpp
  LIBS breakwave::bake LABELS unit TIMEOUT 300)

breakwave_test(mps_validation_tests
  SOURCES courant_test.cpp dambreak_test.cpp extremes_test.cpp hydrostatic_test.cpp wavemaker_test.cpp simulation_helpers.cpp
  LIBS breakwave::bake LABELS validation TIMEOUT 1800)

if(BREAKWAVE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_mps bench_mps.cpp)
    target_link_libraries(bench_mps PRIVATE breakwave::bake benchmark::benchmark)
    target_compile_definitions(bench_mps PRIVATE BREAKWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    breakwave_warnings(bench_mps)
  endif()
  # Screening tool for the dam-break front (not a test): dambreak_front_probe KEY=VALUE...
  add_executable(dambreak_front_probe dambreak_front_probe.cpp simulation_helpers.cpp)
  target_link_libraries(dambreak_front_probe PRIVATE breakwave::bake GTest::gtest)
  target_compile_definitions(dambreak_front_probe PRIVATE BREAKWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  breakwave_warnings(dambreak_front_probe)
endif()
