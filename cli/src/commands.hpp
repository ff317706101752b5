// The subcommands of the `glassbot` executable; each registers itself on the app.
#pragma once

#include <CLI/CLI.hpp>

namespace glassbot::cli {

// Each Add* function adds one subcommand with its flags and the callback that runs it.
// Callbacks throw glassbot::Error on bad input; main() turns that into exit code 2.
void AddVersionCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddSynth2dCommand(CLI::App& app);
void AddDetectCommand(CLI::App& app);
void AddTrainCommand(CLI::App& app);
void AddEvalCommand(CLI::App& app);
void AddDatagenCommand(CLI::App& app);
void AddSweepCommand(CLI::App& app);

}  // namespace glassbot::cli
