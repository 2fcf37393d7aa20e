# Installs the build tree into a fresh prefix, then configures, builds and runs a consumer
# project (and the engine's embedding example, when present) against that prefix only.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed")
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
