# Bake pipeline stages that need no solver: outlines, loop finder, splashes, recorder, assets.
if(NOT TARGET breakwave::bake)
  return()
endif()
# The seam jump on the runtime's output surface (seam_jump.hpp): this test, the beach
# validation and the seam_report tool measure with it.
add_library(breakwave_seam_jump STATIC seam_jump.cpp)
target_include_directories(breakwave_seam_jump PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(breakwave_seam_jump PUBLIC breakwave::bake)
breakwave_warnings(breakwave_seam_jump)

breakwave_test(test_pipeline
  SOURCES outline_test.cpp overturn_test.cpp water_body_test.cpp loop_finder_test.cpp splash_recorder_test.cpp
          asset_builder_test.cpp jitter_test.cpp seam_blend_test.cpp
  LIBS breakwave::bake breakwave_seam_jump
  LABELS unit)

if(BREAKWAVE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_pipeline pipeline_benchmark.cpp)
    target_link_libraries(bench_pipeline PRIVATE breakwave::bake benchmark::benchmark)
    breakwave_warnings(bench_pipeline)
  endif()
endif()
