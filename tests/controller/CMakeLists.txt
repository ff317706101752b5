glassbot_add_test(controller_test
  SOURCES controller_test.cpp
  LIBS glassbot::controller)
