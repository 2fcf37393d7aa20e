# breakwave::bake: offline scene loading, 2D MPS solver, recorder, loop finder,
# outline extraction, asset builder. Depends on runtime + Eigen + toml++.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(OpenMP COMPONENTS CXX)

file(GLOB_RECURSE BREAKWAVE_BAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(breakwave_bake ${BREAKWAVE_BAKE_SOURCES})
add_library(breakwave::bake ALIAS breakwave_bake)
set_target_properties(breakwave_bake PROPERTIES EXPORT_NAME bake)
target_include_directories(breakwave_bake PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(breakwave_bake PUBLIC breakwave::runtime Eigen3::Eigen PkgConfig::TOMLPP)
# The runtime's POSIX file helpers (asset_file_io.hpp: file_kind, read_whole_file), shared
# rather than written twice; the bake is not installed, so nothing outside this tree sees them.
target_link_libraries(breakwave_bake PRIVATE breakwave_runtime_internals)
if(OpenMP_CXX_FOUND)
  target_link_libraries(breakwave_bake PUBLIC OpenMP::OpenMP_CXX)
endif()
breakwave_warnings(breakwave_bake)

# breakwave-bake: one executable, one file per subcommand in tools/.
file(GLOB BREAKWAVE_BAKE_TOOL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
add_executable(breakwave-bake ${BREAKWAVE_BAKE_TOOL_SOURCES})
target_link_libraries(breakwave-bake PRIVATE breakwave::bake breakwave_runtime_internals CLI11::CLI11)
breakwave_warnings(breakwave-bake)
# `plan` reads the trade study's curves from the source tree unless --curves names a file.
target_compile_definitions(breakwave-bake PRIVATE BREAKWAVE_TRADE_CURVES="${PROJECT_SOURCE_DIR}/data/trade/curves.toml")
install(TARGETS breakwave-bake RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
