glassbot_add_test(detector_test
  SOURCES detection_test.cpp
  LIBS glassbot::detector)
