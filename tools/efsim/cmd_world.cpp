// efsim subcommands of the "world" group (see commands.h).
#include "tools/efsim/commands.h"

namespace efsim::cli {

void register_world_commands(CLI::App& /*app*/) {}

}  // namespace efsim::cli
