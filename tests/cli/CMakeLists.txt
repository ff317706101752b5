glassbot_add_test(cli_test
  SOURCES cli_test.cpp synth2d_cli_test.cpp run_test.cpp
  LIBS glassbot::base)
add_dependencies(cli_test glassbot)
