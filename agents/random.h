// The episode's random numbers: one std::mt19937_64 per episode seeded from
// (seed, environment name), and distributions written out here so the
// numbers are identical on every standard library (std:: distributions are
// implementation-defined).
#pragma once
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>

namespace efsim::agents {

using Rng = std::mt19937_64;

// FNV-1a: a fixed, portable hash of the environment name.
inline std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

inline Rng episode_rng(std::uint64_t seed, const std::string& env) {
  const std::uint64_t h = fnv1a(env);
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(h), static_cast<std::uint32_t>(h >> 32)};
  return Rng(seq);
}

inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }
// Box–Muller (one draw per call, two uniforms): simple and portable.
inline double gaussian(Rng& rng, double sigma) {
  if (sigma <= 0) return 0;
  const double u1 = 1.0 - uniform01(rng), u2 = uniform01(rng);
  return sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

}  // namespace efsim::agents
