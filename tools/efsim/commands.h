// The efsim subcommand groups. Each cmd_*.cpp adds its subcommands to the app;
// a callback does the work and throws std::exception on failure, which main()
// turns into one line "efsim: message" on stderr and exit status 1.
#pragma once
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace efsim::cli {

// A failure with its own exit status (e.g. 130 for an interrupted run);
// main() prints "efsim: what()" and returns `status`.
struct ExitError : std::runtime_error {
  ExitError(int status, const std::string& what) : std::runtime_error(what), status(status) {}
  int status;
};

void register_model_commands(CLI::App& app);       // model export|solve|info
void register_learning_commands(CLI::App& app);    // learn, filter
void register_world_commands(CLI::App& app);       // run, generate
void register_render_commands(CLI::App& app);      // render, policy-map, plot, report
void register_experiment_commands(CLI::App& app);  // experiment
void register_debug_commands(CLI::App& app);       // trace, explain

}  // namespace efsim::cli
