// Generated world-parameter tables (see world_params_doc.h).
#include "worlds/world_params_doc.h"

#include <stdexcept>

#include "agents/scenario_params.h"
#include "planner/modia_config.h"

namespace efsim::worlds {

std::string world_params_markdown() {
  std::string out;
  const auto section = [&](const char* title, const std::string& table) {
    out += std::string("\n#### ") + title + "\n\n" + table;
  };
  section("`<environments><behavior name=...>` (one driver behavior, IDM)", planner::param_table_markdown(agents::kBehaviorParams));
  section("`<traffic>`", planner::param_table_markdown(agents::kTrafficParams));
  section("`<perception>`", planner::param_table_markdown(agents::kPerceptionParams));
  section("`<ego route=\"ego_left\">`", planner::param_table_markdown(agents::kEgoParams));
  section("`<episode>`", planner::param_table_markdown(agents::kEpisodeParams));
  section("`<modia>`", planner::param_table_markdown(planner::kModiaParams));
  return out + "\n";
}

std::string replace_params_block(const std::string& readme, const std::string& block) {
  const auto a = readme.find(kParamsBegin);
  const auto b = readme.find(kParamsEnd);
  if (a == std::string::npos || b == std::string::npos || b < a)
    throw std::runtime_error("worlds/README.md: the generated-parameters markers are missing");
  const auto from = a + std::string(kParamsBegin).size();
  return readme.substr(0, from) + "\n" + block + readme.substr(b);
}

}  // namespace efsim::worlds
