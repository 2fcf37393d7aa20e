# Bake pipeline stages that need no solver: outlines, loop finder, splashes, recorder, assets.
if(NOT TARGET breakwave::bake)
  return()
endif()
breakwave_test(test_pipeline
  SOURCES outline_test.cpp
  LIBS breakwave::bake
  LABELS unit)
