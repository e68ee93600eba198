// Issue 10: every writer writes only what its reader accepts, and edge values
// survive writer -> reader unchanged (a test per writer of this folder).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "planner/alpha_file.h"
#include "planner/history_io.h"
#include "planner/model_file.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"

using namespace efsim::planner;

TEST_CASE("writer round trip: .pomdp with extreme probabilities, rewards and discounts") {
  for (double discount : {0.0, 1.0, 0.95}) {
    Pomdp m;
    m.state_names = {"a", "b", "c"};
    m.action_names = {"x"};
    m.observation_names = {"0", "1"};
    m.discount = discount;
    const double tiny = 1e-300;
    m.T = {SparseRows::from_dense({{tiny, 1 - tiny, 0}, {0.1, 0.2, 0.7}, {0, 0, 1}})};
    m.Z = {SparseRows::from_dense({{1, 0}, {0.3, 0.7}, {std::nextafter(0.5, 1.0), std::nextafter(0.5, 0.0)}})};
    m.R = {-1e300, 1e300, std::numeric_limits<double>::denorm_min()};
    m.start = {0.1, 0.2, 0.7};
    const Pomdp back = parse_pomdp(pomdp_to_text(m), "rt.pomdp");
    CHECK(back.discount == m.discount);
    CHECK(back.R == m.R);
    CHECK(back.start == m.start);
    for (std::size_t s = 0; s < 3; ++s) {
      for (std::size_t n = 0; n < 3; ++n) CHECK(back.T[0].at(s, n) == m.T[0].at(s, n));
      for (std::size_t o = 0; o < 2; ++o) CHECK(back.Z[0].at(s, o) == m.Z[0].at(s, o));
    }
  }
}

TEST_CASE("writer round trip: histories with extreme seeds, ids and observations") {
  EpisodeHistory h;
  h.env = "yes-high-aggressive";
  h.seed = std::numeric_limits<std::uint64_t>::max();
  h.steps = {{Action::stop, {}},
             {Action::go, {{std::numeric_limits<int>::max(), 191}, {0, 0}}},
             {Action::edge, {{5, 96}}}};
  std::ostringstream out;
  write_histories(out, std::vector<EpisodeHistory>{h});
  std::istringstream in(out.str());
  const auto back = read_histories(in, "rt.hist");
  REQUIRE(back.size() == 1);
  CHECK(back[0].seed == h.seed);
  REQUIRE(back[0].steps.size() == 3);
  CHECK(back[0].steps[0].observations.empty());
  CHECK(back[0].steps[1].observations[0].rival_id == std::numeric_limits<int>::max());
  CHECK(back[0].steps[1].observations[0].observation == 191);
  // A rival twice in one step would be counted twice: the writer refuses it as the reader does.
  h.steps[2].observations.push_back({5, 97});
  std::ostringstream bad;
  CHECK_THROWS_WITH_AS(write_histories(bad, std::vector<EpisodeHistory>{h}), "history rival_id 5: twice in one step",
                       std::invalid_argument);
}

TEST_CASE("writer round trip: model files, and a non-finite number is refused by the writer") {
  TransitionCounts counts;
  ModelFile m = ModelFile::learned("no-low-normal", counts, 1e12);
  const std::string text = model_to_json_text(m);
  CHECK(model_to_json_text(model_from_json_text(text, "rt.json")) == text);
  m.prior_count = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(model_to_json_text(m), "model file: cannot write the non-finite number inf",
                       std::invalid_argument);
  m.prior_count = 2000;
  m.params.reward_goal = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(model_to_json_text(m), "model file: cannot write params.reward_goal = nan (not finite)",
                       std::invalid_argument);
}

TEST_CASE("writer round trip: .alpha values are printed round-trippably, a non-finite value is refused") {
  QmdpPolicy p;
  p.alpha = {{-0.0, std::numeric_limits<double>::denorm_min(), -1e300, 0.1 + 0.2}, {}};
  const std::string text = alpha_to_text(p);
  // pomdp-solve's layout: action line, values line, blank line; strtod gives the same doubles.
  std::istringstream in(text);
  std::string action, values, blank;
  REQUIRE(static_cast<bool>(std::getline(in, action)));
  REQUIRE(static_cast<bool>(std::getline(in, values)));
  std::istringstream vs(values);
  for (double want : p.alpha[0]) {
    std::string tok;
    REQUIRE(static_cast<bool>(vs >> tok));
    CHECK(std::strtod(tok.c_str(), nullptr) == want);
  }
  CHECK(text.find("\n1\n\n\n") != std::string::npos);  // an empty vector: an empty line
  p.alpha[0][2] = -std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH_AS(alpha_to_text(p), ".alpha: cannot write the non-finite value -inf (vector 0, state 2)",
                       std::invalid_argument);
}

TEST_CASE("writer round trip: --params JSON from a model file's params with edge values") {
  StopUncontrolledParams p;
  p.reward_goal = std::numeric_limits<double>::denorm_min();
  p.reward_crash = -1e300;
  ModelFile m = ModelFile::learned("no-low-normal", TransitionCounts{}, 2000, p);
  const auto j = nlohmann::json::parse(model_to_json_text(m));
  const auto back = params_from_json_text(j["params"].dump(), "p.json");
  CHECK(back.reward_goal == p.reward_goal);
  CHECK(back.reward_crash == -1e300);
  CHECK(same_params(back, p));
}
