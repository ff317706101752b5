// `glassbot version`: the build's version, so reports can name what made them.
#include <iostream>

#include "commands.hpp"

namespace glassbot::cli {

void AddVersionCommand(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("version", "Print the glassbot version");
  cmd->callback([] { std::cout << "glassbot " << GLASSBOT_VERSION << "\n"; });
}

}  // namespace glassbot::cli
