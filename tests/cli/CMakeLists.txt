glassbot_add_test(cli_test
  SOURCES cli_test.cpp detect_cli_test.cpp synth2d_cli_test.cpp run_test.cpp
  LIBS glassbot::base nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(cli_test glassbot)

glassbot_add_test(cmd_render_test
  SOURCES cmd_render_test.cpp
  LIBS glassbot::base nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(cmd_render_test glassbot)

glassbot_add_test(datagen_cli_test
  SOURCES datagen_cli_test.cpp
  LIBS glassbot::base ${OpenCV_LIBS})
add_dependencies(datagen_cli_test glassbot)

glassbot_add_test(eval_cli_test
  SOURCES eval_cli_test.cpp
  LIBS glassbot::base nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(eval_cli_test glassbot)

glassbot_add_test(sweep_cli_test
  SOURCES sweep_cli_test.cpp slurm_test.cpp
  LIBS glassbot::base nlohmann_json::nlohmann_json)
add_dependencies(sweep_cli_test glassbot)

# scripts/train-net (PyTorch, installed by scripts/setup) on tiny renders, the export run by glassbot
glassbot_add_test(train_net_test
  SOURCES train_net_test.cpp
  LIBS glassbot::base nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(train_net_test glassbot)

# scripts/validate: the validation sweeps and the loop frames, on a few short episodes
glassbot_add_test(validate_test
  SOURCES validate_test.cpp
  LIBS glassbot::base nlohmann_json::nlohmann_json ${OpenCV_LIBS})
add_dependencies(validate_test glassbot)
