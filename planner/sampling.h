// Seeded draws for simulating a POMDP (the point-based solver's belief
// collection, `model simulate`): hand-written over std::mt19937_64, whose
// output the standard fixes, so every libstdc++ gives the same numbers.
#pragma once
#include <cstddef>
#include <random>
#include <vector>

namespace efsim::planner {

// Uniform in [0, 1) from the top 53 bits.
inline double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform index in [0, n), n > 0.
inline std::size_t uniform_index(std::mt19937_64& rng, std::size_t n) {
  const auto k = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(n));
  return k < n ? k : n - 1;
}

// A column drawn from a sparse row of {col, p} entries (non-empty, summing
// to 1); rounding short of 1 gives the last entry.
template <class Entries>
std::size_t sample_entry(const Entries& row, std::mt19937_64& rng) {
  const double u = uniform01(rng);
  double acc = 0;
  for (const auto& e : row) {
    acc += e.p;
    if (u < acc) return static_cast<std::size_t>(e.col);
  }
  return static_cast<std::size_t>(row.back().col);
}

// An index drawn from a dense distribution; rounding gives the last index
// with positive mass.
inline std::size_t sample_dense(const std::vector<double>& p, std::mt19937_64& rng) {
  const double u = uniform01(rng);
  double acc = 0;
  std::size_t last = 0;
  for (std::size_t s = 0; s < p.size(); ++s) {
    if (p[s] <= 0) continue;
    last = s;
    acc += p[s];
    if (u < acc) return s;
  }
  return last;
}

}  // namespace efsim::planner
