// Sparse transition counts from episode histories (see the header for the
// pairing rule and how it differs from the public code).
#include "planner/transition_counts.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "planner/stop_uncontrolled.h"

namespace efsim::planner {

void TransitionCounts::add(int s, int a, int next, double n) {
  if (s < 0 || s >= kNumStates)
    throw std::invalid_argument("counts: s = " + std::to_string(s) + " out of range 0..191");
  if (a < 0 || a >= kNumActions)
    throw std::invalid_argument("counts: a = " + std::to_string(a) + " out of range 0..2");
  if (next < 0 || next >= kNumStates)
    throw std::invalid_argument("counts: s' = " + std::to_string(next) + " out of range 0..191");
  if (!std::isfinite(n) || n < 0)
    throw std::invalid_argument("counts: m = " + std::to_string(n) + " must be finite and >= 0");
  if (n == 0) return;
  m_[{s, a, next}] += n;
}

double TransitionCounts::at(int s, int a, int next) const {
  const auto it = m_.find({s, a, next});
  return it == m_.end() ? 0.0 : it->second;
}

double TransitionCounts::row_total(int s, int a) const {
  double sum = 0;
  for (auto it = m_.lower_bound({s, a, 0}); it != m_.end() && it->first.s == s && it->first.a == a; ++it)
    sum += it->second;
  return sum;
}

double TransitionCounts::total() const {
  double sum = 0;
  for (const auto& [k, v] : m_) sum += v;
  return sum;
}

void TransitionCounts::merge(const TransitionCounts& other) {
  for (const auto& [k, v] : other.m_) m_[k] += v;
}

const char* count_source_name(CountSource c) { return c == CountSource::belief ? "belief" : "observation"; }

CountSource parse_count_source(const std::string& name) {
  if (name == "observation") return CountSource::observation;
  if (name == "belief") return CountSource::belief;
  throw std::invalid_argument("count source '" + name + "': want observation or belief");
}

std::size_t add_history(TransitionCounts& counts, const EpisodeHistory& history, CountSource source) {
  const bool belief = source == CountSource::belief;
  const auto value = [&](const RivalObservation& ro, std::size_t t) {
    if (!belief) return ro.observation;
    if (ro.state < 0)
      throw std::invalid_argument("history " + history.env + " seed " + std::to_string(history.seed) + " step " +
                                  std::to_string(t) + " rival " + std::to_string(ro.rival_id) +
                                  ": no belief state recorded (count observations instead)");
    return ro.state;
  };
  std::size_t added = 0;
  for (std::size_t t = 0; t + 1 < history.steps.size(); ++t) {
    const auto& now = history.steps[t];
    const auto& next = history.steps[t + 1];
    // Rival ids are few per step: a small map of step t+1's observations.
    std::unordered_map<int, int> next_obs;
    for (const auto& ro : next.observations) next_obs[ro.rival_id] = value(ro, t + 1);
    const int a = static_cast<int>(now.applied);
    for (const auto& ro : now.observations) {
      const auto it = next_obs.find(ro.rival_id);
      if (it == next_obs.end()) continue;  // unseen at t+1: no pair across the gap
      counts.add(value(ro, t), a, it->second);
      ++added;
    }
  }
  return added;
}

CountSummary count_histories(TransitionCounts& counts, const std::vector<EpisodeHistory>& histories,
                             CountSource source) {
  CountSummary s;
  for (const auto& h : histories) {
    ++s.episodes;
    s.steps += h.steps.size();
    s.transitions += add_history(counts, h, source);
  }
  return s;
}

}  // namespace efsim::planner
