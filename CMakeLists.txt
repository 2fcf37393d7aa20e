cmake_minimum_required(VERSION 3.25)
project(breakwave VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BREAKWAVE_BUILD_BAKE "Build the offline bake library and breakwave-bake" ON)
option(BREAKWAVE_BUILD_ENGINE "Build the GL engine, breakwave-play and breakwave-bench" ON)
option(BREAKWAVE_BUILD_TESTS "Build the test suite" ON)
option(BREAKWAVE_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(BREAKWAVE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(BREAKWAVE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
include(cmake/BreakwaveWarnings.cmake)

if(BREAKWAVE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_subdirectory(runtime)
if(BREAKWAVE_BUILD_BAKE)
  add_subdirectory(bake)
endif()
if(BREAKWAVE_BUILD_ENGINE)
  add_subdirectory(engine)
endif()

if(BREAKWAVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Package config so a game can find_package(breakwave).
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/breakwaveConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/breakwaveConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/breakwave)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/breakwaveConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/breakwaveConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/breakwaveConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/breakwave)
