// Policy maps: beliefs built by hand, pixels against QmdpPolicy::action.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "render/colours.h"
#include "render/policy_map.h"

using namespace efsim;
using namespace efsim::render;

namespace {

// Ego at, aggressiveness normal (1), line of sight no (1); x = 1 + 3(i+.5)/n.
std::vector<double> hand_belief(int rival_lo, double f, double p_block_yes, int aggr = 1, int los = 1) {
  std::vector<double> b(192, 0.0);
  for (int r = 0; r < 2; ++r)
    for (int blk = 0; blk < 2; ++blk)
      b[1 + 4 * (rival_lo + r) + 16 * blk + 32 * aggr + 96 * los] +=
          (r == 0 ? 1 - f : f) * (blk == 0 ? p_block_yes : 1 - p_block_yes);
  return b;
}

}  // namespace

TEST_CASE("policy map belief: the paper's centroid is 50% blocking, half at, half inside") {
  PolicyMapOptions o;
  const auto b = policy_map_belief(2.5, 1.5, o);
  // ego at(1); rival at(1)/inside(2); blocking yes(0)/no(1); normal(1); los no(1).
  CHECK(b[1 + 4 * 1 + 0 + 32 + 96] == doctest::Approx(0.25));
  CHECK(b[1 + 4 * 2 + 16 + 32 + 96] == doctest::Approx(0.25));
  double sum = 0;
  for (double v : b) sum += v;
  CHECK(sum == doctest::Approx(1));
  // Ends: x = 4 is all "after", y = 1 all blocking.
  CHECK(policy_map_belief(4, 1, o)[1 + 4 * 3 + 0 + 32 + 96] == doctest::Approx(1));
  o.clear_line_of_sight = true;
  o.aggressiveness = planner::Aggressiveness::aggressive;
  CHECK(policy_map_belief(1, 2, o)[1 + 0 + 16 + 64 + 0] == doctest::Approx(1));
  CHECK_THROWS_WITH(policy_map_belief(0.5, 1, o), doctest::Contains("x (rival position)"));
  CHECK_THROWS_WITH(policy_map_belief(2, 2.5, o), doctest::Contains("y (blocking)"));
}

TEST_CASE("policy map of the prior model: sampled pixels show the planner's action") {
  const auto pomdp = planner::make_stop_uncontrolled();
  const auto policy = planner::solve_qmdp(pomdp);
  PolicyMapOptions o;
  o.resolution = 60;
  const PolicyMap map = compute_policy_map(policy, o);
  const PolicyMapLayout layout;
  const Image img = draw_policy_map(map, o, layout);
  CHECK(img.width == layout.width);
  CHECK(img.height == layout.height);
  struct Sample {
    int i, j;
  };
  for (const Sample s : {Sample{3, 4}, Sample{29, 31}, Sample{57, 55}}) {
    const double x = 1 + 3 * (s.i + 0.5) / 60, y = 1 + (s.j + 0.5) / 60;
    const int lo = static_cast<int>(x) - 1;
    const auto b = hand_belief(lo, x - (lo + 1), 2 - y);
    const int want = policy.action(b);
    CHECK(map.cell(s.i, s.j).action == want);
    const auto px = layout.pixel_of(x, y);
    CHECK(img.at(px[0], px[1]) == colours::for_action(want));
  }
  std::set<int> actions;
  for (const auto& c : map.cells) actions.insert(c.action);
  MESSAGE("actions present: " << actions.size());
  CHECK(!actions.empty());
}

TEST_CASE("write_policy_map writes the PNG and a CSV row per cell") {
  std::random_device rd;
  const auto dir = std::filesystem::temp_directory_path() / ("efsim-pm-" + std::to_string(rd()));
  PolicyMapOptions o;
  o.resolution = 10;
  const auto map = write_policy_map(planner::make_stop_uncontrolled(), o, dir);
  CHECK(std::filesystem::exists(dir / "policy_map.png"));
  std::ifstream csv(dir / "policy_map.csv");
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  CHECK(line == "x,y,action,value_stop,value_edge,value_go");
  while (std::getline(csv, line)) ++rows;
  CHECK(rows == 100);
  std::filesystem::remove_all(dir);
  o.resolution = 1;
  CHECK_THROWS_WITH(o.validate(), doctest::Contains("resolution: must be in 2..1000"));
}
