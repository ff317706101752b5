glassbot_add_test(render_test
  SOURCES camera_test.cpp renderer_test.cpp scenes_render_test.cpp
  LIBS glassbot::render ${OpenCV_LIBS})
