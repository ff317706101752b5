glassbot_add_test(render_test
  SOURCES camera_test.cpp renderer_test.cpp
  LIBS glassbot::render ${OpenCV_LIBS})
