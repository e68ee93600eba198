// efsim subcommands of the "experiment" group (see commands.h).
#include "tools/efsim/commands.h"

namespace efsim::cli {

void register_experiment_commands(CLI::App& /*app*/) {}

}  // namespace efsim::cli
