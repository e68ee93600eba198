// efsim subcommands of the "learning" group (see commands.h).
#include "tools/efsim/commands.h"

namespace efsim::cli {

void register_learning_commands(CLI::App& /*app*/) {}

}  // namespace efsim::cli
