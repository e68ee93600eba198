// Sparse transition counts m[s,a,s'] learned from episode histories (SPEC §3).
//
// For every rival and every pair of its observations at CONSECUTIVE steps
// t, t+1 (both observed; never across a gap where the rival was unseen),
// m[o_t, a_t, o_{t+1}] += 1 with a_t = steps[t].applied, the action executed
// between the two observations. An observation stands for its most likely
// state, the same tuple (argmax_s Z(o|s) = o for the stop-uncontrolled Z).
// This differs from the paper's public code, which paired a rival's
// consecutive records even across gaps and used the action recorded before
// o_t (off by one).
#pragma once
#include <compare>
#include <cstddef>
#include <map>
#include <string>

#include "planner/history.h"

namespace efsim::planner {

struct TransitionKey {
  int s = 0, a = 0, next = 0;
  auto operator<=>(const TransitionKey&) const = default;
};

class TransitionCounts {
 public:
  // Throws std::invalid_argument naming the field for s/a/next out of range
  // (states 0..191, actions 0..2) or a negative / non-finite n.
  void add(int s, int a, int next, double n = 1);
  double at(int s, int a, int next) const;       // 0 when absent
  double row_total(int s, int a) const;          // Σ_s' m[s,a,s']
  double total() const;                          // Σ over everything
  std::size_t size() const { return m_.size(); } // number of non-zero entries
  bool empty() const { return m_.empty(); }
  // Entries in (s, a, s') order: deterministic iteration.
  const std::map<TransitionKey, double>& entries() const { return m_; }
  void merge(const TransitionCounts& other);     // m += other.m
  bool operator==(const TransitionCounts&) const = default;

 private:
  std::map<TransitionKey, double> m_;
};

// What a history step counts as the rival's state (issue 9).
//  observation: the raw observation tuple (SPEC §3 as written; argmax_s Z(o|s) = o).
//  belief: the DC's most likely state after that step's belief update
//          (RivalObservation::state), which is what the planner can know: a
//          noisy aggressiveness reading that the belief does not follow is
//          not counted as a change of aggressiveness.
enum class CountSource { observation, belief };
const char* count_source_name(CountSource c);       // "observation" | "belief"
CountSource parse_count_source(const std::string& name);  // throws std::invalid_argument

struct CountSummary {
  std::size_t episodes = 0, steps = 0, transitions = 0;
};

// Adds one episode's transitions; returns how many were added. With
// CountSource::belief, a record without a belief state (state < 0) throws
// std::invalid_argument "history ENV seed S step T rival R: no belief state ...".
std::size_t add_history(TransitionCounts& counts, const EpisodeHistory& history,
                        CountSource source = CountSource::observation);
CountSummary count_histories(TransitionCounts& counts, const std::vector<EpisodeHistory>& histories,
                             CountSource source = CountSource::observation);

}  // namespace efsim::planner
