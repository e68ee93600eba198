// efsim experiment reruns give the same bytes for --jobs 1 and --jobs 2
// (every result file, every model, every cached stage), with issue 9's
// settings on and every environment held out; summary.json carries the
// action agreement; <training prior_step_s> converts the prior to the
// planner's step in every model the run writes.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "tests/cli/cli_runner.h"

using efsim::test::TempDir;
using efsim::test::run_efsim;
using efsim::test::write_text;
namespace fs = std::filesystem;

namespace {
std::string world() { return std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml"; }
std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
std::set<std::string> files_under(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  return out;
}
}  // namespace

TEST_CASE("experiment: --jobs 1 and --jobs 2 write the same bytes, summary.json has the agreement") {
  TempDir dir;
  write_text(dir / "c.xml", "<experiment>\n<world file=\"" + world() +
                                "\" decision_period_s=\"0.5\"/>\n<training environments=\"no-low-normal,no-med-aggressive,"
                                "yes-high-normal\" seeds=\"0..3\" count=\"belief\" exploration=\"0.2\"/>\n"
                                "<evaluation holdout=\"all\" efforts=\"1,2\" trials=\"3\"/>\n"
                                "<experience_filter coverage_aware=\"true\"/>\n"
                                "<statistics bootstrap_samples=\"200\"/>\n</experiment>\n");
  for (const char* jobs : {"1", "2"}) {
    const auto r = run_efsim(std::string("experiment --quiet --no-report --jobs ") + jobs + " --config '" +
                             (dir / "c.xml").string() + "' --out '" + (dir / ("j" + std::string(jobs))).string() + "'");
    REQUIRE_MESSAGE(r.status == 0, r.err);
  }
  const auto one = files_under(dir / "j1"), two = files_under(dir / "j2");
  CHECK(one == two);
  int compared = 0;
  for (const auto& f : one) {
    if (f == "run.json") continue;  // wall times and the --jobs value
    CHECK_MESSAGE(read_all(dir / "j1" / f) == read_all(dir / "j2" / f), f);
    ++compared;
  }
  for (const char* f : {"trials.csv", "table1.csv", "table1.md", "summary.json", "agreement.csv", "config.xml"})
    CHECK_MESSAGE(one.count(f) == 1, f);
  // 3 holdouts x (EF, EF counts, entire, NN at E = 1, 2; explicit; prior) = 30 cells, each a model and a cached
  // stage; 3 learned models; 3 training stages (histories + metrics).
  CHECK(compared == 6 + 30 + 3 + 30 + 6);

  const auto summary = nlohmann::json::parse(read_all(dir / "j1" / "summary.json"));
  const auto& ag = summary["agreement"];
  REQUIRE(ag.is_object());
  CHECK(ag["per_holdout"].size() == 30);
  CHECK(ag["per_effort"].size() == 10);  // (4 methods x 2 efforts) + explicit + prior, pooled over holdouts
  std::size_t visited = 0;
  for (const auto& e : ag["per_holdout"])
    if (e["method"] == "prior") visited += e["beliefs_visited"].get<std::size_t>();
  for (const auto& e : ag["per_effort"]) {
    CHECK(e["states"] == 3 * 192);
    CHECK(e["beliefs_visited"] == visited);  // every cell is compared on the same visited beliefs
    if (e["method"] == "explicit-training") CHECK(e["agree_explicit_states"] == 1.0);
    if (e["method"] == "prior") CHECK(e["agree_prior_states"] == 1.0);
  }
  CHECK(visited > 0);
  // agreement.csv and summary.json agree: the pooled share is matches / beliefs over the holdouts.
  double matches = 0;
  for (const auto& e : ag["per_holdout"])
    if (e["method"] == "explicit-training" && e["beliefs_visited"].get<std::size_t>() > 0)
      matches += e["agree_prior_visited"].get<double>() * e["beliefs_visited"].get<double>();
  for (const auto& e : ag["per_effort"])
    if (e["method"] == "explicit-training")
      CHECK(e["agree_prior_visited"].get<double>() == doctest::Approx(matches / static_cast<double>(visited)));
}

TEST_CASE("experiment: <training prior_step_s> converts the prior to the planner's step in every model") {
  TempDir dir;
  write_text(dir / "c.xml", "<experiment>\n<world file=\"" + world() +
                                "\" decision_period_s=\"0.25\"/>\n<training environments=\"no-low-normal,yes-low-normal\" "
                                "seeds=\"0..1\" prior_step_s=\"0.5\"/>\n<evaluation efforts=\"1\" trials=\"1\"/>\n"
                                "<statistics bootstrap_samples=\"50\"/>\n</experiment>\n");
  const auto r = run_efsim("experiment --quiet --no-report --jobs 2 --config '" + (dir / "c.xml").string() +
                           "' --out '" + (dir / "r").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  const auto run = nlohmann::json::parse(read_all(dir / "r" / "run.json"));
  CHECK(run["prior_step_s"] == 0.5);
  CHECK(run["planner_step_s"].get<double>() == doctest::Approx(0.25).epsilon(1e-12));
  // A 0.25 s planner step is half the prior's: factor 0.5.
  for (const char* f : {"models/learned/no-low-normal.json", "models/no-low-normal/prior.json",
                        "models/no-low-normal/experience-filter-E1.json"}) {
    const auto m = nlohmann::json::parse(read_all(dir / "r" / f));
    CHECK_MESSAGE(m["params"]["pos_stays"].get<double>() == doctest::Approx(std::sqrt(0.8)).epsilon(1e-12), f);
    CHECK_MESSAGE(m["params"]["blocking_changes"].get<double>() ==
                      doctest::Approx((1 - std::sqrt(0.6)) / 2).epsilon(1e-12), f);
    CHECK_MESSAGE(m["params"]["clr_line_of_sight_changes"].get<double>() ==
                      doctest::Approx(1 - std::sqrt(0.8)).epsilon(1e-12), f);
  }
}
