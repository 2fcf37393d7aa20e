# breakwave::engine: optional GPU layer (OpenGL 3.3 core, SDL2 window or headless EGL).
find_package(glm REQUIRED)
find_package(SDL2 REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(CLI11 REQUIRED)

# GLSL sources in shaders/ are embedded into the library as raw string literals.
file(GLOB BREAKWAVE_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(BREAKWAVE_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/shader_sources.cpp)
add_custom_command(OUTPUT ${BREAKWAVE_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -DOUTPUT=${BREAKWAVE_SHADER_CPP} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${BREAKWAVE_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders")

file(GLOB BREAKWAVE_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(breakwave_engine ${BREAKWAVE_ENGINE_SOURCES} ${BREAKWAVE_SHADER_CPP})
add_library(breakwave::engine ALIAS breakwave_engine)
set_target_properties(breakwave_engine PROPERTIES OUTPUT_NAME breakwave_engine EXPORT_NAME engine)
target_include_directories(breakwave_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(breakwave_engine PUBLIC breakwave::runtime glm::glm SDL2::SDL2 OpenGL::OpenGL OpenGL::EGL)
breakwave_warnings(breakwave_engine)

# The tools' frame source (an asset file or the synthetic asset), shared by play and bench.
add_library(breakwave_tool_support STATIC tools/wave_source.cpp tools/tool_options.cpp tools/tool_session.cpp
                                            tools/coast_scene.cpp)
target_link_libraries(breakwave_tool_support PUBLIC breakwave::engine CLI11::CLI11)
breakwave_warnings(breakwave_tool_support)

add_executable(breakwave-play tools/play_main.cpp)
target_link_libraries(breakwave-play PRIVATE breakwave_tool_support CLI11::CLI11)
breakwave_warnings(breakwave-play)

add_executable(breakwave-bench tools/bench_main.cpp)
target_link_libraries(breakwave-bench PRIVATE breakwave_tool_support CLI11::CLI11)
breakwave_warnings(breakwave-bench)

add_executable(breakwave-contact-sheet tools/contact_sheet_main.cpp)
target_link_libraries(breakwave-contact-sheet PRIVATE breakwave::engine CLI11::CLI11)
breakwave_warnings(breakwave-contact-sheet)

# The embedding example, built here too so it cannot rot (CI also builds it against the
# installed package).
add_subdirectory(examples)

install(TARGETS breakwave_engine EXPORT breakwaveEngineTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT breakwaveEngineTargets NAMESPACE breakwave::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/breakwave)
install(TARGETS breakwave-play breakwave-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
