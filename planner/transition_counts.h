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

struct CountSummary {
  std::size_t episodes = 0, steps = 0, transitions = 0;
};

// Adds one episode's transitions; returns how many were added.
std::size_t add_history(TransitionCounts& counts, const EpisodeHistory& history);
CountSummary count_histories(TransitionCounts& counts, const std::vector<EpisodeHistory>& histories);

}  // namespace efsim::planner
