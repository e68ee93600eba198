// MODIA's settings: one struct for the planner (planner::Modia) and the world
// file (<modia>, agents::Scenario::modia), declared once with their ranges in
// kModiaParams (issue 11 item 7: agents::ModiaSettings used to repeat
// planner::ModiaConfig field by field).
#pragma once
#include <string>

#include "planner/param_table.h"

namespace efsim::planner {

struct ModiaConfig {
  double drop_after_unseen_s = 1.0;  // a DC whose rival is unseen this long is dropped
  double stop_hold_s = 1.5;          // full stop at the line before anything but stop
  // The planner's step: every decision_period_s (a whole multiple of
  // <episode dt_s>) MODIA senses, updates its beliefs and chooses an action,
  // the ego holds that action in between, and the history records one step.
  // 0 means "every simulation step" (dt_s; the paper's 20 Hz). The learned
  // model then describes the same step the planner uses (issue 9). Used by
  // the episode loop (agents::decision_steps), not by Modia::step.
  double decision_period_s = 0;
  // The offline solver whose policy the DCs ask (planner/solver_registry.h:
  // qmdp | pbvi); the CLI's --solver replaces it. Read apart from the table
  // (a name, not a number).
  std::string solver = "qmdp";
};

inline constexpr Param<ModiaConfig> kModiaParams[] = {
    {"drop_after_unseen_s", &ModiaConfig::drop_after_unseen_s, 0, 3600, "s", "a decision component whose rival is unseen this long is dropped"},
    {"stop_hold_s", &ModiaConfig::stop_hold_s, 0, 3600, "s", "full stop at the line before anything but stop (the stop-sign rule)"},
    {"decision_period_s", &ModiaConfig::decision_period_s, 0, 60, "s", "the planner's step, a whole multiple of `dt_s`; 0 = every simulation step (the paper's 20 Hz)"},
};

}  // namespace efsim::planner
