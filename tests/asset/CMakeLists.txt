# The .bwave asset format: round trip, corruption, atomic writes, the `info` CLI, and a
# benchmark. The tests reach the format's private header (runtime/src/asset_format.hpp)
# to build deliberately damaged files.
add_library(breakwave_synthetic_asset STATIC synthetic_asset.cpp crafted_assets.cpp)
target_link_libraries(breakwave_synthetic_asset PUBLIC breakwave::runtime)
target_include_directories(breakwave_synthetic_asset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           ${PROJECT_SOURCE_DIR}/runtime/src)
breakwave_warnings(breakwave_synthetic_asset)

breakwave_test(asset_tests
  SOURCES asset_roundtrip_test.cpp asset_corruption_test.cpp asset_write_test.cpp
          asset_golden_test.cpp asset_validation_test.cpp
  LIBS breakwave_synthetic_asset breakwave::runtime
  LABELS unit TIMEOUT 300)

# `breakwave-bake info` on a valid asset and on files that are not one. The files are
# made at test time by a small generator, as a fixture.
add_executable(bwave-make-test-files make_test_files.cpp)
target_link_libraries(bwave-make-test-files PRIVATE breakwave_synthetic_asset)
breakwave_warnings(bwave-make-test-files)

if(TARGET breakwave-bake)
  set(files ${CMAKE_CURRENT_BINARY_DIR}/info-files)
  add_test(NAME asset.info.make_files COMMAND bwave-make-test-files ${files})
  set_tests_properties(asset.info.make_files PROPERTIES FIXTURES_SETUP asset_info_files LABELS unit)

  add_test(NAME asset.info.valid COMMAND breakwave-bake info ${files}/valid.bwave)
  set_tests_properties(asset.info.valid PROPERTIES FIXTURES_REQUIRED asset_info_files LABELS unit
    PASS_REGULAR_EXPRESSION "scene +synthetic flume.*frames +34.*compression")

  foreach(case empty:empty random:bad.magic text:bad.magic truncated:truncated missing:cannot.open)
    string(REPLACE ":" ";" parts ${case})
    list(GET parts 0 file)
    list(GET parts 1 expect)
    add_test(NAME asset.info.${file} COMMAND ${CMAKE_COMMAND}
      "-DCMD=$<TARGET_FILE:breakwave-bake>;info;${files}/${file}.bwave" "-DEXPECT=${expect}"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_one_line_failure.cmake)
    set_tests_properties(asset.info.${file} PROPERTIES FIXTURES_REQUIRED asset_info_files
      LABELS unit)
  endforeach()
  # A version-1 file: refused with the hint to rebake, naming the file.
  add_test(NAME asset.info.version_one COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bake>;info;${PROJECT_SOURCE_DIR}/tests/asset/data/small-v1.0.bwave"
    "-DEXPECT=small-v1.0.bwave: version 1 asset: rebake with this tool"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_one_line_failure.cmake)
  set_tests_properties(asset.info.version_one PROPERTIES LABELS unit)
endif()

if(BREAKWAVE_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(asset_benchmark asset_benchmark.cpp)
    target_link_libraries(asset_benchmark PRIVATE breakwave_synthetic_asset benchmark::benchmark)
    breakwave_warnings(asset_benchmark)
  endif()
endif()
