# cmake --install, then a tiny game project finds breakwave with find_package and links it.
set(consumer_projects ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
if(EXISTS ${PROJECT_SOURCE_DIR}/engine/examples/CMakeLists.txt AND TARGET breakwave_engine)
  list(APPEND consumer_projects ${PROJECT_SOURCE_DIR}/engine/examples)
endif()
string(REPLACE ";" "|" consumer_projects_arg "${consumer_projects}")  # "|": survives -D
add_test(NAME install.find_package_consumer COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
  "-DPROJECTS=${consumer_projects_arg}" -DRUNTIME_PROJECT=${CMAKE_CURRENT_SOURCE_DIR}/runtime_consumer
  -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES LABELS integration TIMEOUT 600)
