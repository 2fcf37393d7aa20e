# Test suite. Each area has its own folder; labels: unit, validation, image, integration.
find_package(GTest REQUIRED)
include(GoogleTest)
set(BREAKWAVE_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# breakwave_test(NAME SOURCES... LIBS ... LABELS ...): a GoogleTest executable under ctest.
function(breakwave_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${BREAKWAVE_TESTS_DIR})  # temp_dir_test.hpp
  target_compile_definitions(${name} PRIVATE
    BREAKWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BREAKWAVE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  breakwave_warnings(${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB BREAKWAVE_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${BREAKWAVE_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
