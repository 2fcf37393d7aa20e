# libFuzzer targets; only with -DBREAKWAVE_FUZZ=ON and clang. See docs/asset-format.md
# ("Fuzzing") for how to build and run them; scripts/fuzz.sh is the CI stage.
#   asset_fuzzer   the .bwave reader
#   create_fuzzer  load -> WaveInstance::create -> advance + build (what a game runs)
if(NOT BREAKWAVE_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BREAKWAVE_FUZZ needs clang (CC=clang CXX=clang++), not ${CMAKE_CXX_COMPILER_ID}")
endif()

# The runtime sources are compiled into each fuzzer itself, so they get libFuzzer's coverage
# instrumentation without changing how breakwave::runtime is built.
file(GLOB BREAKWAVE_FUZZ_ASSET_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/src/asset*.cpp)
file(GLOB BREAKWAVE_FUZZ_RUNTIME_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/src/*.cpp)
add_executable(asset_fuzzer asset_fuzzer.cpp ${BREAKWAVE_FUZZ_ASSET_SOURCES})
add_executable(create_fuzzer create_fuzzer.cpp ${BREAKWAVE_FUZZ_RUNTIME_SOURCES})
foreach(fuzzer asset_fuzzer create_fuzzer)
  target_include_directories(${fuzzer} PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include
                             ${PROJECT_SOURCE_DIR}/runtime/src)
  target_link_libraries(${fuzzer} PRIVATE PkgConfig::ZSTD)
  target_compile_definitions(${fuzzer} PRIVATE BREAKWAVE_VERSION="${PROJECT_VERSION}")
  target_compile_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
  target_link_options(${fuzzer} PRIVATE -fsanitize=fuzzer,address,undefined)
  breakwave_warnings(${fuzzer})
endforeach()
