// The one executable: `glassbot SUBCOMMAND ...`. Turns errors into one line and an exit code:
// 2 for bad input (a file, a flag, a value), 1 for an internal failure.
#include <csignal>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "glassbot/error.hpp"

int main(int argc, char** argv) {
  // past a file-size limit (ulimit -f) a write then fails with EFBIG, which is reported as an
  // error naming the file, instead of SIGXFSZ killing the process mid-line
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"glassbot: detect and avoid semi-transparent obstacles in simulation"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "Print help for every subcommand");
  glassbot::cli::AddVersionCommand(app);
  glassbot::cli::AddRunCommand(app);
  glassbot::cli::AddRenderCommand(app);
  glassbot::cli::AddSynth2dCommand(app);
  glassbot::cli::AddDetectCommand(app);
  glassbot::cli::AddTrainCommand(app);
  glassbot::cli::AddEvalCommand(app);
  glassbot::cli::AddDatagenCommand(app);
  glassbot::cli::AddSweepCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const glassbot::Error& e) {
    std::cerr << "glassbot: error: " << e.what() << "\n";
    return e.kind() == glassbot::Error::Kind::kBadInput ? 2 : 1;
  } catch (const std::exception& e) {
    std::cerr << "glassbot: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
