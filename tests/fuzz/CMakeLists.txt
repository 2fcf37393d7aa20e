# libFuzzer target for the .bwave reader; only with -DBREAKWAVE_FUZZ=ON and clang.
# See docs/asset-format.md ("Fuzzing") for how to build and run it.
if(NOT BREAKWAVE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BREAKWAVE_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

# The asset sources are compiled into the fuzzer itself, so they get libFuzzer's coverage
# instrumentation without changing how breakwave::runtime is built.
file(GLOB BREAKWAVE_FUZZ_ASSET_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/src/asset*.cpp)
add_executable(asset_fuzzer asset_fuzzer.cpp ${BREAKWAVE_FUZZ_ASSET_SOURCES})
target_include_directories(asset_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include
                           ${PROJECT_SOURCE_DIR}/runtime/src)
target_link_libraries(asset_fuzzer PRIVATE PkgConfig::ZSTD)
target_compile_options(asset_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(asset_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
breakwave_warnings(asset_fuzzer)
