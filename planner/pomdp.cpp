// SparseRows helpers and Pomdp::validate (SPEC §8: every bad value is named).
#include "planner/pomdp.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace efsim::planner {

double SparseRows::at(std::size_t r, std::size_t c) const {
  if (r >= rows()) return 0;
  for (const Entry& e : row(r))
    if (static_cast<std::size_t>(e.col) == c) return e.p;
  return 0;
}

SparseRows SparseRows::from_dense(const std::vector<std::vector<double>>& rows) {
  SparseRows out;
  out.row_start.reserve(rows.size() + 1);
  out.row_start.push_back(0);
  for (const auto& r : rows) {
    for (std::size_t c = 0; c < r.size(); ++c)
      if (r[c] != 0.0) out.entries.push_back({static_cast<std::int32_t>(c), r[c]});
    out.row_start.push_back(static_cast<std::int32_t>(out.entries.size()));
  }
  return out;
}

namespace {

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string named(const char* what, std::size_t i, const std::vector<std::string>& names) {
  std::string s = std::string(what) + " " + std::to_string(i);
  if (i < names.size()) s += " (" + names[i] + ")";
  return s;
}

// One family of matrices (T or Z): per action, rows over `row_names`,
// columns over `col_names`, each row a probability distribution.
void validate_matrices(const char* label, const std::vector<SparseRows>& m, const Pomdp& p,
                       const char* row_kind, const std::vector<std::string>& row_names,
                       const char* col_kind, const std::vector<std::string>& col_names) {
  const std::string L(label);
  if (m.size() != p.num_actions())
    throw std::invalid_argument(L + ": has " + std::to_string(m.size()) +
                                " action matrices, want " + std::to_string(p.num_actions()));
  for (std::size_t a = 0; a < m.size(); ++a) {
    const SparseRows& rows = m[a];
    const std::string act = named("action", a, p.action_names);
    if (rows.rows() != row_names.size())
      throw std::invalid_argument(L + ": " + act + ": has " + std::to_string(rows.rows()) +
                                  " rows, want " + std::to_string(row_names.size()));
    if (rows.row_start.front() != 0 ||
        static_cast<std::size_t>(rows.row_start.back()) != rows.entries.size())
      throw std::invalid_argument(L + ": " + act + ": row_start does not cover the entries");
    for (std::size_t r = 0; r < rows.rows(); ++r) {
      if (rows.row_start[r] > rows.row_start[r + 1])
        throw std::invalid_argument(L + ": " + act + ": row_start decreases at row " +
                                    std::to_string(r));
      const std::string where = L + ": " + act + ", " + named(row_kind, r, row_names);
      double sum = 0;
      for (const SparseRows::Entry& e : rows.row(r)) {
        if (e.col < 0 || static_cast<std::size_t>(e.col) >= col_names.size())
          throw std::invalid_argument(where + ": column " + std::to_string(e.col) +
                                      " out of range");
        if (!std::isfinite(e.p) || e.p < 0 || e.p > 1)
          throw std::invalid_argument(where + ": probability " + num(e.p) + " of " +
                                      named(col_kind, static_cast<std::size_t>(e.col), col_names) +
                                      " outside [0,1]");
        sum += e.p;
      }
      if (std::abs(sum - 1.0) > 1e-9)
        throw std::invalid_argument(where + ": row sums to " + num(sum) + " (want 1)");
    }
  }
}

}  // namespace

void Pomdp::validate() const {
  if (state_names.empty()) throw std::invalid_argument("POMDP has no states");
  if (action_names.empty()) throw std::invalid_argument("POMDP has no actions");
  if (observation_names.empty()) throw std::invalid_argument("POMDP has no observations");
  if (!std::isfinite(discount) || discount < 0 || discount > 1)
    throw std::invalid_argument("discount " + num(discount) + " outside [0,1]");
  validate_matrices("T", T, *this, "state", state_names, "next state", state_names);
  validate_matrices("Z", Z, *this, "state", state_names, "observation", observation_names);
  if (R.size() != num_states() * num_actions())
    throw std::invalid_argument("R: has " + std::to_string(R.size()) + " values, want " +
                                std::to_string(num_states() * num_actions()));
  for (std::size_t i = 0; i < R.size(); ++i)
    if (!std::isfinite(R[i]))
      throw std::invalid_argument("R: " + named("action", i % num_actions(), action_names) + ", " +
                                  named("state", i / num_actions(), state_names) +
                                  ": reward is not finite");
  if (!start.empty()) {
    if (start.size() != num_states())
      throw std::invalid_argument("start: has " + std::to_string(start.size()) +
                                  " values, want " + std::to_string(num_states()));
    double sum = 0;
    for (std::size_t s = 0; s < start.size(); ++s) {
      if (!std::isfinite(start[s]) || start[s] < 0 || start[s] > 1)
        throw std::invalid_argument("start: " + named("state", s, state_names) + ": probability " +
                                    num(start[s]) + " outside [0,1]");
      sum += start[s];
    }
    if (std::abs(sum - 1.0) > 1e-9)
      throw std::invalid_argument("start: sums to " + num(sum) + " (want 1)");
  }
}

}  // namespace efsim::planner
