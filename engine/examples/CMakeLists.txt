# The smallest game loop embedding breakwave: load an asset, expand it with the runtime,
# draw it with the engine in an SDL2 window. Builds against an installed breakwave
# (cmake -S engine/examples -B build-example -DCMAKE_PREFIX_PATH=<install prefix>)
# or inside the breakwave tree, where the targets already exist.
cmake_minimum_required(VERSION 3.25)
project(breakwave_embedding_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

if(NOT TARGET breakwave::engine)
  find_package(breakwave REQUIRED COMPONENTS runtime engine)
endif()

add_executable(breakwave-embedding-example main.cpp)
target_link_libraries(breakwave-embedding-example PRIVATE breakwave::runtime breakwave::engine)
