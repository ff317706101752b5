glassbot_add_test(render_test
  SOURCES camera_test.cpp fittings_render_test.cpp reflections_test.cpp renderer_test.cpp
          scenes_render_test.cpp texture_tiles_test.cpp
  LIBS glassbot::render ${OpenCV_LIBS})
# the mipmap test checks an internal module against GL's definition of the levels
target_include_directories(render_test PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
