// MODIA arbitration (SPEC §2). DCs live in a map keyed by rival id so every
// pass is in rival-id order and the outcome does not depend on input order.
#include "planner/modia.h"

#include <cstring>
#include <set>
#include <stdexcept>

namespace efsim::planner {

namespace {
// The DC's belief becomes `next` (swapped in); its cached values go unless
// the bits did not change.
void replace_belief(Modia::Component& dc, std::vector<double>& next) {
  if (std::memcmp(dc.belief.data(), next.data(), next.size() * sizeof(double)) != 0) dc.values.clear();
  dc.belief.swap(next);
}
}  // namespace

bool stop_sign_released(double stopped_at_line_s, double hold_s) {
  return stopped_at_line_s >= hold_s;
}

const char* reason_name(DecisionReason r) {
  switch (r) {
    case DecisionReason::stop_sign_rule: return "stop-sign rule";
    case DecisionReason::decision_component: return "decision component";
    case DecisionReason::no_dc: return "no DC -> go";
  }
  return "?";
}

Modia::Modia(const Pomdp& model, const BeliefPolicy& policy, ModiaConfig config)
    : model_(&model), policy_(&policy), config_(config), updater_(model) {
  if (model.num_actions() == 0) throw std::invalid_argument("MODIA: the model has no actions");
  bool fits = policy.num_actions() == model.num_actions();
  if (fits && policy.needs_belief()) try {
      policy.values(BeliefUpdater::uniform(model.num_states()));  // throws on a state-count mismatch
    } catch (const std::invalid_argument&) {
      fits = false;
    }
  if (!fits) throw std::invalid_argument("MODIA: the policy does not match the model's sizes");
  if (!(config.drop_after_unseen_s >= 0))
    throw std::invalid_argument("MODIA: drop_after_unseen_s must be >= 0");
  scratch_.resize(model.num_states());
}

ModiaDecision Modia::step(double t, Action applied, std::span<const DcInput> observed,
                          bool stop_released) {
  const int a = static_cast<int>(applied);
  std::map<int, int> obs;  // rival id -> observation, sorted
  for (const DcInput& in : observed) {
    if (in.observation < 0 || static_cast<std::size_t>(in.observation) >= model_->num_observations())
      throw std::invalid_argument("MODIA: rival " + std::to_string(in.rival_id) + ": observation " +
                                  std::to_string(in.observation) + " out of range");
    if (!obs.emplace(in.rival_id, in.observation).second)
      throw std::invalid_argument("MODIA: rival " + std::to_string(in.rival_id) +
                                  " observed twice in one step");
  }

  ModiaDecision d;
  if (!policy_->needs_belief()) {  // always-go and the like: no DCs, the policy alone
    d.planned = static_cast<Action>(policy_->action({}));
    d.reason = DecisionReason::no_dc;
    d.action = stop_released ? d.planned : Action::stop;
    if (!stop_released) d.reason = DecisionReason::stop_sign_rule;
    return d;
  }
  // Unseen DCs: drop when too old, else predict only.
  for (auto it = dcs_.begin(); it != dcs_.end();) {
    if (obs.count(it->first)) { ++it; continue; }
    if (t - it->second.last_seen_t >= config_.drop_after_unseen_s) {
      d.dropped.push_back(it->first);
      it = dcs_.erase(it);
      continue;
    }
    updater_.predict(it->second.belief, a, scratch_);
    replace_belief(it->second, scratch_);
    ++it;
  }
  // Observed rivals: create (uniform) if new, then the full update.
  std::set<int> created, fell_back;
  for (const auto& [id, o] : obs) {
    auto [it, is_new] = dcs_.try_emplace(id);
    if (is_new) {
      it->second.belief = BeliefUpdater::uniform(model_->num_states());
      created.insert(id);
    }
    if (updater_.update(it->second.belief, a, o, scratch_).fallback) fell_back.insert(id);
    replace_belief(it->second, scratch_);
    it->second.last_seen_t = t;
  }

  // Each DC's action on its updated belief; the safest one wins.
  int safest = -1;
  for (auto& [id, dc] : dcs_) {
    DcStep st;
    st.rival_id = id;
    st.created = created.count(id) > 0;
    const auto o = obs.find(id);
    st.observed = o != obs.end();
    st.observation = st.observed ? o->second : -1;
    st.fallback = fell_back.count(id) > 0;
    if (dc.values.empty()) dc.values = policy_->values(dc.belief);
    st.values = dc.values;
    const int best = argmax_lowest(st.values);
    st.wanted = static_cast<Action>(best);
    if (safest < 0 || best < safest) {  // strict: the lowest rival id keeps a tie
      safest = best;
      d.deciding_rival = id;
    }
    d.dcs.push_back(std::move(st));
  }
  if (safest < 0) {
    d.planned = Action::go;
    d.reason = DecisionReason::no_dc;
  } else {
    d.planned = static_cast<Action>(safest);
    d.reason = DecisionReason::decision_component;
  }
  d.action = d.planned;
  if (!stop_released) {
    d.action = Action::stop;
    d.reason = DecisionReason::stop_sign_rule;
  }
  return d;
}

}  // namespace efsim::planner
