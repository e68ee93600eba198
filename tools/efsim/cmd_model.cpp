// efsim subcommands of the "model" group (see commands.h).
#include "tools/efsim/commands.h"

namespace efsim::cli {

void register_model_commands(CLI::App& /*app*/) {}

}  // namespace efsim::cli
