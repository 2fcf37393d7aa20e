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

# The tools end to end, headless: the bench writes its table, JSON and PNG; the player
# opens a window through SDL's offscreen driver (no X server), plays and screenshots.
if(TARGET breakwave-bench)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  file(REMOVE ${out}/bench_synthetic.json ${out}/bench_synthetic.png ${out}/play_synthetic.png)
  add_test(NAME engine.bench.synthetic COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--frames;4;--warmup;1;--lines;32;--size;160x90;--json;${out}/bench_synthetic.json;--png;${out}/bench_synthetic.png"
    "-DFILES=${out}/bench_synthetic.json;${out}/bench_synthetic.png"
    "-DEXPECT=median;fps;peak memory;triangles/frame"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.no_render COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--frames;4;--lines;16;--no-render"
    "-DEXPECT=no rendering;fps"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.play.offscreen COMMAND ${CMAKE_COMMAND} -E env SDL_VIDEODRIVER=offscreen
    ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-play>;--synthetic;--frames;3;--lines;16;--size;160x90;--screenshot;${out}/play_synthetic.png"
    "-DFILES=${out}/play_synthetic.png" "-DEXPECT=3 frames"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  set_tests_properties(engine.bench.synthetic engine.bench.no_render engine.play.offscreen
    PROPERTIES LABELS integration TIMEOUT 120)
endif()
