// The prior stop-uncontrolled model (SPEC §1): T and Z as normalized products
// of per-factor terms, R by the SPEC's rules in their stated order.
#include "planner/stop_uncontrolled.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

namespace efsim::planner {

const char* action_name(Action a) {
  switch (a) {
    case Action::stop: return "stop";
    case Action::edge: return "edge";
    case Action::go: return "go";
  }
  return "?";
}

Action parse_action(const std::string& s) {
  if (s == "stop") return Action::stop;
  if (s == "edge") return Action::edge;
  if (s == "go") return Action::go;
  throw std::invalid_argument("unknown action '" + s + "' (want stop, edge or go)");
}

int StateTuple::index() const {
  return static_cast<int>(ego) + 4 * static_cast<int>(rival) + 16 * (blocking ? 0 : 1) +
         32 * static_cast<int>(aggressiveness) + 96 * (clear_line_of_sight ? 0 : 1);
}

StateTuple StateTuple::from_index(int index) {
  if (index < 0 || index >= kNumStates)
    throw std::out_of_range("state index " + std::to_string(index) + " outside [0,192)");
  StateTuple t;
  t.ego = static_cast<Position>(index % 4);
  t.rival = static_cast<Position>((index / 4) % 4);
  t.blocking = (index / 16) % 2 == 0;
  t.aggressiveness = static_cast<Aggressiveness>((index / 32) % 3);
  t.clear_line_of_sight = (index / 96) % 2 == 0;
  return t;
}

const FactoredSpace& stop_uncontrolled_space() {
  // A function-local constant, not mutable global state.
  static const FactoredSpace space({
      {"ego_pos", {"before", "at", "inside", "after"}},
      {"rival_pos", {"before", "at", "inside", "after"}},
      {"rival_blocking", {"yes", "no"}},
      {"rival_aggressiveness", {"cautious", "normal", "aggressive"}},
      {"clr_line_of_sight", {"yes", "no"}},
  });
  return space;
}

namespace {

// Every field with its JSON key, so validate/to_json/from_json share one list.
template <class P, class F>
void for_each_field(P& p, F&& f) {
  f("discount", p.discount);
  f("pos_stays", p.pos_stays);
  f("pos_stays_edge", p.pos_stays_edge);
  f("blocking_changes", p.blocking_changes);
  f("aggressiveness_changes", p.aggressiveness_changes);
  f("clr_line_of_sight_changes", p.clr_line_of_sight_changes);
  f("obs_p_ego_pos", p.obs_p_ego_pos);
  f("obs_p_rival_pos", p.obs_p_rival_pos);
  f("obs_p_blocking", p.obs_p_blocking);
  f("obs_p_aggressiveness", p.obs_p_aggressiveness);
  f("obs_p_line_of_sight", p.obs_p_line_of_sight);
  f("reward_stop", p.reward_stop);
  f("reward_edge", p.reward_edge);
  f("reward_go", p.reward_go);
  f("reward_goal", p.reward_goal);
  f("reward_crash", p.reward_crash);
  f("reward_blocking_not_stop", p.reward_blocking_not_stop);
  f("reward_edge_occluded", p.reward_edge_occluded);
}

// Position factor term (ego under edge/go, or rival): stays with p_stay, one
// step forward with 1-p_stay, "after" absorbing.
double advance(int from, int to, double p_stay) {
  if (from == 3) return to == 3 ? 1.0 : 0.0;
  if (to == from) return p_stay;
  if (to == from + 1) return 1.0 - p_stay;
  return 0.0;
}

double transition_term(const StateTuple& s, Action a, const StateTuple& n,
                       const StopUncontrolledParams& p) {
  const int e = static_cast<int>(s.ego), en = static_cast<int>(n.ego);
  double ego;
  if (a == Action::stop) ego = en == e ? 1.0 : 0.0;
  else ego = advance(e, en, a == Action::edge ? p.pos_stays_edge : p.pos_stays);
  if (ego == 0) return 0;
  const double rival = advance(static_cast<int>(s.rival), static_cast<int>(n.rival), p.pos_stays);
  const double blk = n.blocking == s.blocking ? 1.0 - p.blocking_changes : p.blocking_changes;
  const double aggr = n.aggressiveness == s.aggressiveness ? (1.0 - p.aggressiveness_changes) / 2
                                                           : p.aggressiveness_changes;
  double los;
  if (s.ego == Position::at) {
    if (s.clear_line_of_sight) los = n.clear_line_of_sight ? 1.0 : 0.0;
    else if (a == Action::stop) los = n.clear_line_of_sight ? 0.0 : 1.0;
    else los = n.clear_line_of_sight ? p.clr_line_of_sight_changes
                                     : 1.0 - p.clr_line_of_sight_changes;
  } else {
    los = n.clear_line_of_sight == s.clear_line_of_sight ? 1.0 : 0.0;
  }
  return ego * rival * blk * aggr * los;
}

double obs_term(int o, int s, int n, double p) { return o == s ? p : (1.0 - p) / (n - 1); }

double observation_term(const StateTuple& s, const StateTuple& o, const StopUncontrolledParams& p) {
  return obs_term(static_cast<int>(o.ego), static_cast<int>(s.ego), 4, p.obs_p_ego_pos) *
         obs_term(static_cast<int>(o.rival), static_cast<int>(s.rival), 4, p.obs_p_rival_pos) *
         obs_term(o.blocking, s.blocking, 2, p.obs_p_blocking) *
         obs_term(static_cast<int>(o.aggressiveness), static_cast<int>(s.aggressiveness), 3,
                  p.obs_p_aggressiveness) *
         obs_term(o.clear_line_of_sight, s.clear_line_of_sight, 2, p.obs_p_line_of_sight);
}

double reward(const StateTuple& s, Action a, const StopUncontrolledParams& p) {
  double r = a == Action::stop ? p.reward_stop : a == Action::edge ? p.reward_edge : p.reward_go;
  if (s.ego == Position::after && a == Action::go) r = p.reward_goal;
  else if (s.ego == Position::inside && s.rival == Position::inside && s.blocking)
    r = p.reward_crash;
  if (s.blocking && a != Action::stop) r += p.reward_blocking_not_stop;
  if (!s.clear_line_of_sight && a == Action::edge) r += p.reward_edge_occluded;
  return r;
}

// Rows of products, each normalized to sum 1; a row whose product is all
// zero cannot happen for valid parameters (the "stay" terms are positive or
// the forward move takes the mass) but is reported rather than divided by 0.
SparseRows normalized_rows(std::vector<std::vector<double>> rows, const char* what, Action a) {
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double sum = 0;
    for (double v : rows[r]) sum += v;
    if (!(sum > 0))
      throw std::invalid_argument(std::string(what) + ": action " + action_name(a) + ", state " +
                                  stop_uncontrolled_space().name(r) +
                                  ": every entry is 0 with these parameters");
    for (double& v : rows[r]) v /= sum;
  }
  return SparseRows::from_dense(rows);
}

}  // namespace

void StopUncontrolledParams::validate() const {
  for_each_field(*this, [](const char* key, const double& v) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("params: ") + key + ": not a finite number");
  });
  if (discount < 0 || discount >= 1)
    throw std::invalid_argument("params: discount: " + std::to_string(discount) +
                                " outside [0,1)");
  const std::pair<const char*, double> probs[] = {
      {"pos_stays", pos_stays},
      {"pos_stays_edge", pos_stays_edge},
      {"blocking_changes", blocking_changes},
      {"aggressiveness_changes", aggressiveness_changes},
      {"clr_line_of_sight_changes", clr_line_of_sight_changes},
      {"obs_p_ego_pos", obs_p_ego_pos},
      {"obs_p_rival_pos", obs_p_rival_pos},
      {"obs_p_blocking", obs_p_blocking},
      {"obs_p_aggressiveness", obs_p_aggressiveness},
      {"obs_p_line_of_sight", obs_p_line_of_sight},
  };
  for (const auto& [key, v] : probs)
    if (v < 0 || v > 1)
      throw std::invalid_argument(std::string("params: ") + key + ": " + std::to_string(v) +
                                  " outside [0,1]");
}

Pomdp make_stop_uncontrolled(const StopUncontrolledParams& params) {
  params.validate();
  const FactoredSpace& space = stop_uncontrolled_space();
  Pomdp m;
  m.discount = params.discount;
  for (int s = 0; s < kNumStates; ++s) m.state_names.push_back(space.name(s));
  m.observation_names = m.state_names;
  for (int a = 0; a < kNumActions; ++a) m.action_names.push_back(action_name(Action(a)));

  std::vector<StateTuple> tuples;
  for (int s = 0; s < kNumStates; ++s) tuples.push_back(StateTuple::from_index(s));

  std::vector<std::vector<double>> zrows(kNumStates, std::vector<double>(kNumStates));
  for (int s = 0; s < kNumStates; ++s)
    for (int o = 0; o < kNumStates; ++o) zrows[s][o] = observation_term(tuples[s], tuples[o], params);
  for (int a = 0; a < kNumActions; ++a) {
    std::vector<std::vector<double>> trows(kNumStates, std::vector<double>(kNumStates));
    for (int s = 0; s < kNumStates; ++s)
      for (int n = 0; n < kNumStates; ++n)
        trows[s][n] = transition_term(tuples[s], Action(a), tuples[n], params);
    m.T.push_back(normalized_rows(std::move(trows), "T", Action(a)));
    m.Z.push_back(normalized_rows(zrows, "Z", Action(a)));
  }
  m.R.resize(kNumStates * kNumActions);
  for (int s = 0; s < kNumStates; ++s)
    for (int a = 0; a < kNumActions; ++a)
      m.R[s * kNumActions + a] = reward(tuples[s], Action(a), params);
  m.validate();
  return m;
}

void to_json(nlohmann::json& j, const StopUncontrolledParams& p) {
  j = nlohmann::json::object();
  for_each_field(p, [&](const char* key, const double& v) { j[key] = v; });
}

void from_json(const nlohmann::json& j, StopUncontrolledParams& p) {
  if (!j.is_object()) throw std::invalid_argument("params: want a JSON object");
  StopUncontrolledParams out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for_each_field(out, [&](const char* key, double& v) {
      if (it.key() != key) return;
      known = true;
      if (!it.value().is_number())
        throw std::invalid_argument(std::string("params: ") + key + ": want a number");
      v = it.value().get<double>();
    });
    if (!known) throw std::invalid_argument("params: unknown key '" + it.key() + "'");
  }
  out.validate();
  p = out;
}

}  // namespace efsim::planner
