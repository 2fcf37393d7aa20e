# Runtime unit tests (label unit) and the runtime benchmark.
add_library(breakwave_runtime_synthetic STATIC synthetic_asset.cpp)
target_link_libraries(breakwave_runtime_synthetic PUBLIC breakwave::runtime)
breakwave_warnings(breakwave_runtime_synthetic)

breakwave_test(runtime_noise_test SOURCES noise_test.cpp LIBS breakwave::runtime breakwave_runtime_internals LABELS unit)
breakwave_test(runtime_line_sampler_test SOURCES line_sampler_test.cpp LIBS breakwave::runtime breakwave_runtime_internals LABELS unit)
breakwave_test(runtime_tiling_test SOURCES tiling_test.cpp LIBS breakwave::runtime breakwave_runtime_internals LABELS unit)
breakwave_test(runtime_strip_tiling_test SOURCES strip_tiling_test.cpp
               LIBS breakwave::runtime breakwave_runtime_internals breakwave_runtime_synthetic LABELS unit)
breakwave_test(runtime_wave_instance_test SOURCES wave_instance_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic LABELS unit)
breakwave_test(runtime_exact_time_test SOURCES exact_time_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic LABELS unit)
breakwave_test(runtime_allocation_test SOURCES allocation_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic LABELS unit)
breakwave_test(runtime_spray_test SOURCES spray_test.cpp
               LIBS breakwave::runtime breakwave_runtime_internals breakwave_runtime_synthetic LABELS unit)
breakwave_test(runtime_foam_test SOURCES foam_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic LABELS unit)
breakwave_test(runtime_extremes_test SOURCES extremes_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic LABELS unit)
# create's cost on the crafted assets of issue 15; reaches the internal foam and decimation.
breakwave_test(runtime_create_cost_test SOURCES create_cost_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic breakwave_synthetic_asset LABELS unit)
target_include_directories(runtime_create_cost_test PRIVATE ${PROJECT_SOURCE_DIR}/runtime/src)

if(BREAKWAVE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_runtime bench_runtime.cpp)
  target_link_libraries(bench_runtime PRIVATE breakwave::runtime breakwave_runtime_synthetic benchmark::benchmark)
  breakwave_warnings(bench_runtime)
endif()

# Surface error between two builds, in metres and pixels: lod_error and the planner's test.
add_library(breakwave_surface_error STATIC surface_error.cpp)
target_link_libraries(breakwave_surface_error PUBLIC breakwave::runtime)
target_include_directories(breakwave_surface_error PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
breakwave_warnings(breakwave_surface_error)

# lod_error: surface error of each quality knob against its time saving (a measurement, not a test).
add_executable(lod_error lod_error.cpp)
target_link_libraries(lod_error PRIVATE breakwave::runtime breakwave_runtime_synthetic breakwave_surface_error)
breakwave_warnings(lod_error)

# bench_build: a build's CPU time by phase over a fixed run of frames; scripts/build-ab.sh compiles
# the same file against an older runtime (a measurement).
add_executable(bench_build bench_build.cpp)
target_link_libraries(bench_build PRIVATE breakwave::runtime breakwave_runtime_synthetic)
breakwave_warnings(bench_build)

# bench_create: create's time and peak memory on the crafted assets of issue 15 (a measurement).
add_executable(bench_create bench_create.cpp)
target_link_libraries(bench_create PRIVATE breakwave::runtime breakwave_synthetic_asset)
breakwave_warnings(bench_create)
breakwave_test(runtime_placement_test SOURCES placement_test.cpp
               LIBS breakwave::runtime breakwave_runtime_synthetic LABELS unit)
