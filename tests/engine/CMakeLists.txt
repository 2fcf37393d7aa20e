# Engine image tests: headless EGL (Mesa llvmpipe here), fixed frames compared with golden
# PNGs in golden/. On a mismatch the new image and a diff land in this build folder.
if(TARGET breakwave_engine)
  breakwave_test(engine_image_test SOURCES image_test.cpp runtime_image_test.cpp hero_view_test.cpp gpu_buffer_test.cpp render_fixture.cpp
                 coast_scene_test.cpp
                 LIBS breakwave::engine breakwave_tool_support LABELS image TIMEOUT 300)
  target_compile_definitions(engine_image_test PRIVATE
    BREAKWAVE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    BREAKWAVE_IMAGE_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  target_include_directories(engine_image_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
  # coast_scene_test: the tools' coast scene through the tools' set-up (engine/tools).
  target_include_directories(engine_image_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/tools)
  breakwave_test(engine_unit_test SOURCES image_compare_test.cpp ground_mesh_test.cpp world_passes_test.cpp camera_test.cpp hero_views_test.cpp
                 LIBS breakwave::engine LABELS unit)
  target_include_directories(engine_unit_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
endif()

# The tools end to end, headless: the bench writes its table, JSON and PNG; the player
# opens a window through SDL's offscreen driver (no X server), plays and screenshots.
if(TARGET breakwave-bench)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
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
  # The tools' level of detail: on by default (2 mm decimation, thinning resolved from the
  # opening view to a positive distance), off with --full-quality, as given otherwise.
  add_test(NAME engine.bench.default_lod COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--frames;2;--lines;16;--no-render"
    "-DEXPECT=LOD: decimation 0.002 m, thinning from (0\\.[0-9]*[1-9]|[1-9])[0-9.]* m\n"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.full_quality COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--frames;2;--lines;16;--no-render;--full-quality"
    "-DEXPECT=LOD: decimation 0 m, thinning from 0 m \\(full quality\\)"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.given_lod COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--frames;2;--lines;16;--no-render;--decimate;0.001;--thin-distance;3"
    "-DEXPECT=LOD: decimation 0.001 m, thinning from 3 m\n"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.full_quality_conflict COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--full-quality;--decimate;0.001" "-DEXPECT=excludes"
    -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
  # The runtime's bit-identity: the hash of the surfaces built for 30 frames of the synthetic
  # asset (16 lines, scale 1, default LOD) is the same in two runs and the committed value.
  # How to update it when the surface is meant to change: tests/engine/hash_twice.cmake.
  add_test(NAME engine.bench.surface_hash COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--no-render;--frames;30;--warmup;0;--lines;16;--scale;1;--hash"
    -DEXPECT_HASH=d7b5e551a797f1d6
    -P ${CMAKE_CURRENT_SOURCE_DIR}/hash_twice.cmake)
  # The hero views and the start time: each preset renders, a bad name is refused.
  add_test(NAME engine.bench.hero_views COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--frames;2;--warmup;0;--lines;32;--size;160x90;--camera;crest;--time;overturn;--pass-times"
    "-DEXPECT=camera crest, start time [0-9.]+ s;gpu ocean;gpu spray"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.bad_camera COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--camera;sideways" "-DEXPECT=is not one of overview"
    -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
  add_test(NAME engine.bench.bad_time COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--time;soon" "-DEXPECT=--time 'soon'"
    -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
  # The coast scene (--scene coast): both waves built, the buoy riding them, a picture; the
  # player shows it too; the flume's hero views are refused there.
  add_test(NAME engine.bench.coast COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--scene;coast;--frames;4;--warmup;1;--lines;32;--size;320x180;--png;${out}/bench_coast.png"
    "-DFILES=${out}/bench_coast.png"
    "-DEXPECT=scene coast: 2 waves, [1-9][0-9]* \\+ [1-9][0-9]* triangles, buoy at"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.play.coast COMMAND ${CMAKE_COMMAND} -E env SDL_VIDEODRIVER=offscreen
    ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-play>;--synthetic;--scene;coast;--frames;3;--lines;16;--size;160x90;--screenshot;${out}/play_coast.png"
    "-DFILES=${out}/play_coast.png" "-DEXPECT=coast scene \\(two waves and a buoy\\);3 frames"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.coast_hero_view COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;--synthetic;--scene;coast;--camera;crest"
    "-DEXPECT=--scene coast has overview only" -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
  set_tests_properties(engine.bench.surface_hash engine.bench.hero_views engine.bench.bad_camera engine.bench.bad_time
    engine.bench.coast engine.play.coast engine.bench.coast_hero_view
    PROPERTIES LABELS integration TIMEOUT 120)
  set_tests_properties(engine.bench.synthetic engine.bench.no_render engine.play.offscreen engine.bench.default_lod
    engine.bench.full_quality engine.bench.given_lod engine.bench.full_quality_conflict
    PROPERTIES LABELS integration TIMEOUT 120)

  # The same through a .bwave file: the bench and the embedding example load it.
  add_executable(engine_make_test_asset make_test_asset.cpp)
  target_link_libraries(engine_make_test_asset PRIVATE breakwave::engine)
  breakwave_warnings(engine_make_test_asset)
  set(asset ${out}/synthetic_test.bwave)
  add_test(NAME engine.asset.write COMMAND engine_make_test_asset ${asset})
  set_tests_properties(engine.asset.write PROPERTIES FIXTURES_SETUP engine_asset LABELS integration)
  add_test(NAME engine.bench.asset COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;${asset};--frames;4;--warmup;1;--lines;32;--size;160x90;--json;${out}/bench_asset.json"
    "-DFILES=${out}/bench_asset.json" "-DEXPECT=synthetic_test.bwave;gpu finish"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tool.cmake)
  add_test(NAME engine.bench.missing_asset COMMAND ${CMAKE_COMMAND}
    "-DCMD=$<TARGET_FILE:breakwave-bench>;${out}/no_such.bwave" "-DEXPECT=no_such.bwave"
    -P ${PROJECT_SOURCE_DIR}/tests/cli/expect_failure.cmake)
  set(example_tests engine.bench.asset)
  if(TARGET breakwave-embedding-example)
    add_test(NAME engine.example.offscreen COMMAND ${CMAKE_COMMAND} -E env SDL_VIDEODRIVER=offscreen
      $<TARGET_FILE:breakwave-embedding-example> ${asset} 3)
    list(APPEND example_tests engine.example.offscreen)
  endif()
  set_tests_properties(${example_tests} PROPERTIES FIXTURES_REQUIRED engine_asset LABELS integration TIMEOUT 120)
  set_tests_properties(engine.bench.missing_asset PROPERTIES LABELS integration)
endif()
