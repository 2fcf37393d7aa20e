# breakwave::runtime: what a game links. zstd only; no bake, no engine.
file(GLOB BREAKWAVE_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(breakwave_runtime ${BREAKWAVE_RUNTIME_SOURCES})
add_library(breakwave::runtime ALIAS breakwave_runtime)
set_target_properties(breakwave_runtime PROPERTIES OUTPUT_NAME breakwave_runtime EXPORT_NAME runtime)
target_include_directories(breakwave_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(breakwave_runtime PRIVATE PkgConfig::ZSTD)
# The version macro is for this tree's tools and libraries only, not the installed package's users.
target_compile_definitions(breakwave_runtime PUBLIC $<BUILD_INTERFACE:BREAKWAVE_VERSION="${PROJECT_VERSION}">)
breakwave_warnings(breakwave_runtime)
# The runtime's internal headers (runtime/src), for white-box tests and the bake's use of the
# file helpers (asset_file_io.hpp): not installed.
add_library(breakwave_runtime_internals INTERFACE)
target_include_directories(breakwave_runtime_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(breakwave_runtime_internals INTERFACE breakwave_runtime)
# sqrt without the errno check and selects that may evaluate both sides, so the smoothing and
# normal loops vectorise; IEEE results are unchanged (same bits, checked by the hash tests).
target_compile_options(breakwave_runtime PRIVATE -fno-math-errno -fno-trapping-math)

install(TARGETS breakwave_runtime EXPORT breakwaveRuntimeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT breakwaveRuntimeTargets NAMESPACE breakwave::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/breakwave)
