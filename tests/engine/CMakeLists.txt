# Engine image tests: headless EGL (Mesa llvmpipe here), fixed frames compared with golden
# PNGs in golden/. On a mismatch the new image and a diff land in this build folder.
if(TARGET breakwave_engine)
  breakwave_test(engine_image_test SOURCES image_test.cpp render_fixture.cpp
                 LIBS breakwave::engine LABELS image TIMEOUT 300)
  target_compile_definitions(engine_image_test PRIVATE
    BREAKWAVE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    BREAKWAVE_IMAGE_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  breakwave_test(engine_unit_test SOURCES image_compare_test.cpp ground_mesh_test.cpp camera_test.cpp
                 LIBS breakwave::engine LABELS unit)
  target_include_directories(engine_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
endif()
