# The `glassbot` executable and its subcommands (one file each).
add_executable(glassbot
  src/main.cpp
  src/cmd_version.cpp)
target_compile_options(glassbot PRIVATE ${GLASSBOT_WARNINGS})
target_compile_definitions(glassbot PRIVATE GLASSBOT_VERSION="${PROJECT_VERSION}")
target_link_libraries(glassbot PRIVATE
  CLI11::CLI11 nlohmann_json::nlohmann_json
  glassbot::detector glassbot::scenes glassbot::render glassbot::sim)
# `run` needs the scene loader; until it is in the tree the command is left out
if(EXISTS ${PROJECT_SOURCE_DIR}/scenes/include/glassbot/scenes/loader.hpp)
  target_sources(glassbot PRIVATE src/cmd_run.cpp src/cmd_render.cpp)
  target_compile_definitions(glassbot PRIVATE GLASSBOT_HAVE_RUN=1)
endif()
