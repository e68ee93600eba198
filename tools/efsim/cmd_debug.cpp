// efsim subcommands of the "debug" group (see commands.h).
#include "tools/efsim/commands.h"

namespace efsim::cli {

void register_debug_commands(CLI::App& /*app*/) {}

}  // namespace efsim::cli
