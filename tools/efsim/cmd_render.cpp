// efsim subcommands of the "render" group (see commands.h).
#include "tools/efsim/commands.h"

namespace efsim::cli {

void register_render_commands(CLI::App& /*app*/) {}

}  // namespace efsim::cli
