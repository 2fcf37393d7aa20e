# A game with its own renderer: links only breakwave::runtime. tests/install configures it with
# SDL2, OpenGL and glm made unfindable, with plain find_package(breakwave) and with
# COMPONENTS runtime (BREAKWAVE_COMPONENTS).
cmake_minimum_required(VERSION 3.25)
project(breakwave_runtime_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(BREAKWAVE_COMPONENTS "" CACHE STRING "components to ask find_package(breakwave) for")
if(BREAKWAVE_COMPONENTS)
  find_package(breakwave REQUIRED COMPONENTS ${BREAKWAVE_COMPONENTS})
else()
  find_package(breakwave REQUIRED)
endif()
# Nothing of the engine's world, and no definitions, reach a runtime-only game.
get_target_property(links breakwave::runtime INTERFACE_LINK_LIBRARIES)
get_target_property(definitions breakwave::runtime INTERFACE_COMPILE_DEFINITIONS)
if(links MATCHES "glm|SDL|OpenGL" OR definitions)
  message(FATAL_ERROR "breakwave::runtime leaks links '${links}' or definitions '${definitions}'")
endif()
add_executable(runtime_consumer main.cpp)
target_link_libraries(runtime_consumer PRIVATE breakwave::runtime)
