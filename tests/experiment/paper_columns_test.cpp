// Issue 10: the paper measured one holdout (no-low-normal); its figures are
// written beside that holdout's cells only.
#include <doctest/doctest.h>

#include <sstream>
#include <vector>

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
      r.raw.outcome = "goal";  // trials.csv refuses an empty outcome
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
  const auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::string cell;
    std::istringstream in(l);
    while (std::getline(in, cell, ',')) f.push_back(cell);
    if (!l.empty() && l.back() == ',') f.emplace_back();
    return f;
  };
  std::getline(csv, line);  // header: which columns are the paper's
  const std::vector<std::string> header = split(line);
  std::vector<std::size_t> paper_cols;
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i].rfind("paper_", 0) == 0) paper_cols.push_back(i);
  REQUIRE(paper_cols.size() == 6);
  int paper_rows = 0, rows = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("all,", 0) == 0) continue;
    ++rows;
    const std::vector<std::string> f = split(line);
    REQUIRE(f.size() == header.size());
    bool empty_paper = true;
    for (const std::size_t i : paper_cols) empty_paper = empty_paper && f[i].empty();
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
