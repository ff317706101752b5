# The `glassbot` executable and its subcommands (one file each).
add_executable(glassbot
  src/main.cpp
  src/cmd_version.cpp
  src/cmd_synth2d.cpp
  src/cmd_detect.cpp
  src/cmd_train.cpp
  src/cmd_eval.cpp
  src/cmd_run.cpp
  src/cmd_render.cpp
  src/cmd_datagen.cpp
  src/cmd_sweep.cpp)
target_compile_options(glassbot PRIVATE ${GLASSBOT_WARNINGS})
target_compile_definitions(glassbot PRIVATE GLASSBOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(glassbot PRIVATE
  CLI11::CLI11 nlohmann_json::nlohmann_json
  glassbot::detector glassbot::scenes glassbot::render glassbot::sim)
