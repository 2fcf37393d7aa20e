# Installs the build tree into a fresh prefix, then configures, builds and runs a consumer
# project (and the engine's embedding example, when present) against that prefix only; then a
# runtime-only game (RUNTIME_PROJECT) with SDL2, OpenGL and glm made unfindable, once with plain
# find_package(breakwave) and once with COMPONENTS runtime. Checks that only the public
# runtime headers are installed.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
endif()
file(GLOB installed RELATIVE ${WORK}/prefix/include/breakwave ${WORK}/prefix/include/breakwave/*)
list(REMOVE_ITEM installed engine)
set(public asset.hpp frame_geometry.hpp placement.hpp resource_limits.hpp status.hpp wave_instance.hpp
           wave_settings.hpp)
if(NOT installed STREQUAL public)
  message(FATAL_ERROR "installed runtime headers are '${installed}', the public API is '${public}'")
endif()
string(REPLACE "|" ";" PROJECTS "${PROJECTS}")
foreach(project_dir ${PROJECTS})
  get_filename_component(name ${project_dir} NAME)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${project_dir} -B ${WORK}/${name} -G Ninja
                          -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "configuring ${project_dir} against the install tree failed")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/${name} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building ${project_dir} against the install tree failed")
  endif()
endforeach()
execute_process(COMMAND ${WORK}/consumer/consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer built against the install tree failed to run")
endif()
foreach(components "" "runtime")
  set(dir ${WORK}/runtime_only_${components})
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${RUNTIME_PROJECT} -B ${dir} -G Ninja
                          -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                          -DBREAKWAVE_COMPONENTS=${components}
                          -DCMAKE_DISABLE_FIND_PACKAGE_SDL2=ON -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=ON
                          -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "a runtime-only consumer (components '${components}') without SDL2, OpenGL and glm failed to configure")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${dir} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "building the runtime-only consumer (components '${components}') failed")
  endif()
  execute_process(COMMAND ${dir}/runtime_consumer RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the runtime-only consumer (components '${components}') failed to run")
  endif()
endforeach()
