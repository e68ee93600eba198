// Issue 10: the paper measured one holdout (no-low-normal); its figures are
// written beside that holdout's cells only.
#include <doctest/doctest.h>

#include <sstream>

#include "planner/environment.h"
#include "tests/cli/cli_runner.h"
#include "tools/experiment/config.h"
#include "tools/experiment/experiment.h"
#include "tools/experiment/results.h"

using namespace efsim::experiment;
using efsim::test::read_text;
using efsim::test::TempDir;

TEST_CASE("results: paper_* columns only for the paper's holdout") {
  ExperimentConfig c;
  c.world_file = "unused.xml";
  for (const char* e : {"no-low-normal", "yes-low-normal"}) c.training_envs.push_back(efsim::planner::parse_environment(e));
  c.training_seeds = {0};
  c.holdouts = c.training_envs;
  c.efforts = {1};
  c.trials = 2;
  c.bootstrap_samples = 50;
  c.text = "<experiment/>";
  std::vector<TrialRow> t;
  for (const char* h : {"no-low-normal", "yes-low-normal"})
    for (std::uint64_t s = 0; s < 2; ++s) {
      TrialRow r{h, kExperienceFilter, 1, s, {}, 0, 0, 0};
      r.raw.collision_risk = r.raw.discomfort = r.raw.time_taken = 1;
      t.push_back(r);
      r.method = kExplicitTraining;
      r.effort = 0;
      t.push_back(r);
    }
  normalize_trials(t);
  TempDir dir;
  write_results(c, t, dir.path);
  std::istringstream csv(read_text(dir / "table1.csv"));
  std::string line;
  std::getline(csv, line);  // header
  int paper_rows = 0, rows = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("all,", 0) == 0) continue;
    ++rows;
    const bool empty_paper = line.size() >= 6 && line.substr(line.size() - 6) == ",,,,,,";
    CAPTURE(line);
    if (line.rfind("no-low-normal,explicit", 0) == 0) {
      CHECK(!empty_paper);  // the paper has an explicit-training row
      ++paper_rows;
    }
    if (line.rfind("yes-low-normal,", 0) == 0) CHECK(empty_paper);
  }
  CHECK(rows >= 4);
  CHECK(paper_rows == 1);
}
