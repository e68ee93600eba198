// efsim: the command line. Parses flags with CLI11 and dispatches to the
// subcommand groups; owns the error-to-exit-status policy:
//   0 success (and --help), 1 a failure while running (bad file, bad value),
//   2 a usage error (unknown flag, missing argument).
#include <cstdio>
#include <exception>
#include <iostream>

#include "tools/efsim/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "efsim: a headless T-intersection driving simulator with the MODIA planner and\n"
      "the Experience Filter (Yildiz et al., IEEE IV 2023). Run 'efsim COMMAND --help'."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("efsim ") + EFSIM_VERSION);
  efsim::cli::register_model_commands(app);
  efsim::cli::register_learning_commands(app);
  efsim::cli::register_world_commands(app);
  efsim::cli::register_render_commands(app);
  efsim::cli::register_experiment_commands(app);
  efsim::cli::register_debug_commands(app);
  efsim::cli::register_import_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "efsim: " << e.what() << "\n";
    std::cerr << "Run with --help for usage.\n";
    return 2;
  } catch (const efsim::cli::ExitError& e) {
    std::cerr << "efsim: " << e.what() << "\n";
    return e.status;
  } catch (const std::exception& e) {
    std::cerr << "efsim: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
