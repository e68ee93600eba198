// The efsim subcommand groups. Each cmd_*.cpp adds its subcommands to the app;
// a callback does the work and throws std::exception on failure, which main()
// turns into one line "efsim: message" on stderr and exit status 1.
#pragma once
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace efsim::cli {

// Flag checks whose messages say the allowed range in words (issue 10:
// CLI11's PositiveNumber printed DBL_MAX with 300 digits, and an unsigned
// option read "-1" as 18446744073709551615).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        double v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v) || !(v > 0))
          return "must be a number > 0, got '" + s + "'";
        return {};
      },
      "NUMBER > 0");
}
inline CLI::Validator whole_number(long long lo, const char* what = "") {
  return CLI::Validator(
      [lo, what](std::string& s) -> std::string {
        long long v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v < lo)
          return "must be a whole number >= " + std::to_string(lo) + what + ", got '" + s + "'";
        return {};
      },
      "INT >= " + std::to_string(lo));
}
// A seed: a whole number 0..18446744073709551615, digits only.
inline CLI::Validator seed_number() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || s[0] == '-' || s[0] == '+' || r.ec != std::errc() || r.ptr != s.data() + s.size())
          return "a seed is a whole number from 0 to 18446744073709551615, got '" + s + "'";
        return {};
      },
      "SEED");
}

// A failure with its own exit status (e.g. 130 for an interrupted run);
// main() prints "efsim: what()" and returns `status`.
struct ExitError : std::runtime_error {
  ExitError(int status, const std::string& what) : std::runtime_error(what), status(status) {}
  int status;
};

// A shipped file of worlds/ (t_intersection.xml, table1.xml): ./worlds/NAME
// when run from a checkout, else the installed data folder next to the
// executable (EXE_DIR/../share/efsim/worlds/NAME), else the source tree's;
// "worlds/NAME" when none exists (the loader's error then names it).
std::string shipped_world_file(const std::string& name);

void register_model_commands(CLI::App& app);       // model export|solve|info
void register_learning_commands(CLI::App& app);    // learn, filter
void register_world_commands(CLI::App& app);       // run, generate
void register_render_commands(CLI::App& app);      // render, policy-map, plot, report
void register_experiment_commands(CLI::App& app);  // experiment
void register_debug_commands(CLI::App& app);       // trace, explain
void register_import_commands(CLI::App& app);      // import (SUMO network / OpenDRIVE -> world file)

}  // namespace efsim::cli
