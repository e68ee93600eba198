// The stop-uncontrolled decision problem of one rival at a stop-controlled
// intersection (SPEC §1): 192 states, actions stop/edge/go, same 192 observations.
#pragma once
#include <array>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "planner/factored_space.h"
#include "planner/pomdp.h"

namespace efsim::planner {

enum class Action : int { stop = 0, edge = 1, go = 2 };  // also the safety order
inline constexpr int kNumActions = 3;
const char* action_name(Action a);        // "stop" | "edge" | "go"
Action parse_action(const std::string&);  // throws std::invalid_argument

enum class Position : int { before = 0, at = 1, inside = 2, after = 3 };
enum class Aggressiveness : int { cautious = 0, normal = 1, aggressive = 2 };

// One observation (or state) tuple, value indices in the SPEC's order.
struct StateTuple {
  Position ego = Position::before;
  Position rival = Position::before;
  bool blocking = false;            // stored as factor value 0 = yes, 1 = no
  Aggressiveness aggressiveness = Aggressiveness::normal;
  bool clear_line_of_sight = false; // factor value 0 = yes, 1 = no

  int index() const;                 // ego + 4·rival + 16·blk + 32·aggr + 96·los
  static StateTuple from_index(int index);
  bool operator==(const StateTuple&) const = default;
};
inline constexpr int kNumStates = 192;

// The five factors with their value names (ego_pos, rival_pos, rival_blocking,
// rival_aggressiveness, clr_line_of_sight).
const FactoredSpace& stop_uncontrolled_space();

// Every parameter of the prior model, SPEC defaults. Readable from JSON
// (model files carry them) so a user can change them.
struct StopUncontrolledParams {
  double discount = 0.95;
  double pos_stays = 0.80;
  double pos_stays_edge = 0.95;
  double blocking_changes = 0.20;
  double aggressiveness_changes = 0.00;
  double clr_line_of_sight_changes = 0.20;
  double obs_p_ego_pos = 0.75;
  double obs_p_rival_pos = 0.75;
  double obs_p_blocking = 0.90;
  double obs_p_aggressiveness = 0.55;
  double obs_p_line_of_sight = 0.55;
  double reward_stop = -100, reward_edge = -1, reward_go = 0;
  double reward_goal = 3000;       // ego after and go
  double reward_crash = -20000;    // ego = rival = inside, blocking
  double reward_blocking_not_stop = -100;
  double reward_edge_occluded = 50;
  void validate() const;           // throws std::invalid_argument naming the field
};

// T, Z and R built from the parameters; state k is StateTuple::from_index(k),
// state names like "at-before-no-normal-yes".
Pomdp make_stop_uncontrolled(const StopUncontrolledParams& params = {});

// JSON form of the parameters: an object whose keys are the field names above
// ("discount", "pos_stays", ..., "reward_edge_occluded"); missing keys keep the
// SPEC default, an unknown key or a non-number throws std::invalid_argument
// naming the key, and the result is validated (found by ADL for nlohmann::json).
void to_json(nlohmann::json& j, const StopUncontrolledParams& p);
void from_json(const nlohmann::json& j, StopUncontrolledParams& p);

}  // namespace efsim::planner
