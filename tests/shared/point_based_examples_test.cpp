// The point-based solver on the real .pomdp files of ../shared (skipped
// without them): Tiger's optimal value (19.37 at γ = 0.95), and on Hallway
// the bound order (point-based ≤ QMDP at the start belief) and a simulated
// return above QMDP's, where information matters.
#include <doctest/doctest.h>

#include <filesystem>

#include "planner/alpha_file.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"
#include "planner/simulate.h"
#include "planner/solver_registry.h"

using namespace efsim::planner;

namespace {
std::string example(const char* name) {
  return (std::filesystem::path(EFSIM_SHARED_DIR) / "pomdp-examples" / name).string();
}
}  // namespace

TEST_CASE("shared: Tiger.pomdp: pbvi reaches the optimal 19.37 from below, QMDP's 189 is above") {
  const Pomdp m = read_pomdp_file(example("Tiger.pomdp"));
  const SolvedPolicy p = solve_policy("pbvi", m);
  CHECK(p.converged);
  const std::vector<double> half{0.5, 0.5};
  CHECK(p.policy.value(half) <= 19.3714 + 1e-3);
  CHECK(p.policy.value(half) >= 19.3714 - 0.05);
  CHECK(solve_qmdp(m).value(half) == doctest::Approx(189).epsilon(1e-5));
}

TEST_CASE("shared: Hallway.pomdp: pbvi is below QMDP's bound and beats it in simulation") {
  const Pomdp m = read_pomdp_file(example("Hallway.pomdp"));
  const QmdpPolicy q = solve_qmdp(m);
  const SolvedPolicy p = solve_policy("pbvi", m);
  CHECK(p.policy.num_vectors() > 20);
  CHECK(p.policy.value(m.start) <= q.value(m.start));
  const SimulationResult rq = simulate_policy(m, q, 300, 100, 1);
  const SimulationResult rp = simulate_policy(m, p.policy, 300, 100, 1);
  CHECK(rp.mean - rp.ci95 > rq.mean + rq.ci95);
  // Written and read back, the policy simulates to the same bytes.
  const AlphaPolicy back = parse_alpha(alpha_to_text(p.policy), "h.alpha", m.num_states(), m.num_actions());
  CHECK(simulate_policy(m, back, 20, 50, 3).mean == simulate_policy(m, p.policy, 20, 50, 3).mean);
}
