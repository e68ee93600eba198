// efsim experiment end to end on a tiny config: every output file and its
// columns, a run killed mid-way and resumed gives byte-identical trials.csv,
// and a bad config is refused with FILE:LINE: message.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <nlohmann/json.hpp>

#include "render/colours.h"
#include "tests/cli/cli_runner.h"

using namespace efsim::test;

namespace {

std::string tiny_config(const TempDir& dir) {
  const std::string path = (dir / "tiny.xml").string();
  write_text(path, std::string("<experiment>\n  <world file='") + EFSIM_SOURCE_DIR +
                       "/worlds/t_intersection.xml'/>\n"
                       "  <training environments='no-low-normal,yes-high-aggressive,no-high-cautious' seeds='0..5'/>\n"
                       "  <evaluation holdout='no-low-normal' efforts='1,2' trials='3'/>\n"
                       "  <statistics bootstrap_samples='200'/>\n</experiment>\n");
  return path;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

}  // namespace

TEST_CASE("experiment: a tiny config writes every result file with its columns") {
  TempDir dir;
  const auto cfg = tiny_config(dir);
  const auto r = run_efsim("experiment --quiet --jobs 2 --config '" + cfg + "' --out '" + (dir / "res").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.out.find("table:") != std::string::npos);
  const auto res = dir.path / "res";
  CHECK(first_line(read_text(res / "trials.csv")) ==
        "holdout,method,effort,seed,outcome,collisions,min_distance,collision_risk,discomfort,time_taken,"
        "total_time,min_ttc,min_pet,collision_risk_norm,discomfort_norm,time_taken_norm");
  // (EF, entire, NN) × 2 efforts + explicit + prior = 8 cells × 3 trials, plus the header.
  const auto trials = read_text(res / "trials.csv");
  CHECK(std::count(trials.begin(), trials.end(), '\n') == 25);
  CHECK(trials.find(",prior,0,") != std::string::npos);
  CHECK(first_line(read_text(res / "table1.csv")).rfind("holdout,method,effort,n,collision_risk_mean,collision_risk_std,", 0) == 0);
  CHECK(read_text(res / "table1.md").find("| Explicit training | − |") != std::string::npos);
  const auto summary = nlohmann::json::parse(read_text(res / "summary.json"));
  CHECK(summary["claims"].size() == 6);  // the paper's 3, explicit-vs-prior, ef-vs-prior, ef-distance-to-explicit
  const auto run = nlohmann::json::parse(read_text(res / "run.json"));
  CHECK(run["stages"].size() == 4);
  CHECK(run["stages"][0]["episodes_run"] == 18);
  for (const char* f : {"models/learned/yes-high-aggressive.json", "models/no-low-normal/experience-filter-E1.json",
                        "models/no-low-normal/entire-dataset-E2.json", "models/no-low-normal/nearest-neighbour-E2.json",
                        "models/no-low-normal/explicit-training.json", "config.xml", "report.html"})
    CHECK_MESSAGE(std::filesystem::exists(res / f), f);
  // The report references only files that exist, and has the pictures it promises.
  const std::string html = read_text(res / "report.html");
  int refs = 0;
  for (std::size_t at = html.find("src=\""); at != std::string::npos; at = html.find("src=\"", at + 1)) {
    const auto end = html.find('"', at + 5);
    const std::string ref = html.substr(at + 5, end - at - 5);
    CHECK_MESSAGE(std::filesystem::exists(res / ref), ref);
    ++refs;
  }
  CHECK(refs == 12);  // the policy-map figure (3 panels), 5 sample episodes (a sheet and a video each), their profiles
  // One efsim view page per sample episode, linked from the report.
  int pages = 0;
  for (std::size_t at = html.find("href=\""); at != std::string::npos; at = html.find("href=\"", at + 1)) {
    const std::string ref = html.substr(at + 6, html.find('"', at + 6) - at - 6);
    if (ref.find("episode_") == std::string::npos) continue;
    CHECK_MESSAGE(read_text(res / ref).find("<script id=\"efsim-data\"") != std::string::npos, ref);
    ++pages;
  }
  CHECK(pages == 5);  // one per method with a model: prior, EF, entire, NN, explicit
  CHECK(html.find("<svg") != std::string::npos);
  CHECK(html.find("Explicit training") != std::string::npos);
  // One palette (render/colours.h): every colour the charts draw is a series
  // neutral, an action colour (in its frame meaning) or the grid's grey; no
  // per-method chromatic colours.
  {
    namespace c = efsim::render::colours;
    const auto hex = [](efsim::render::Rgba k) {
      char b[8];
      std::snprintf(b, sizeof b, "#%02x%02x%02x", k.r, k.g, k.b);
      return std::string(b);
    };
    const std::set<std::string> allowed{hex(c::series_black), hex(c::series_grey), hex(c::series_band),
                                        hex(c::action_stop),  hex(c::action_edge), hex(c::action_go),
                                        "#dddddd"};
    int colours_seen = 0;
    for (const char* attr : {"stroke=\"#", "fill=\"#"})
      for (std::size_t at = html.find(attr); at != std::string::npos; at = html.find(attr, at + 1)) {
        const std::string col = html.substr(html.find('#', at), 7);
        CHECK_MESSAGE(allowed.count(col) == 1, col);
        ++colours_seen;
      }
    CHECK(colours_seen > 10);
    CHECK(html.find("#d4f4d4") == std::string::npos);  // the old green "holds" background
  }
  // efsim report rewrites it from the results folder alone (no --world: no snapshots).
  const auto rep = run_efsim("report --results '" + res.string() + "' --out '" + (dir / "r.html").string() + "'");
  REQUIRE_MESSAGE(rep.status == 0, rep.err);
  CHECK(read_text(dir / "r.html").find("episode_") == std::string::npos);
  CHECK(std::filesystem::exists(dir.path / "r_files" / "policy_maps.png"));
  CHECK(std::filesystem::exists(dir.path / "r_files" / "policy_maps.svg"));
}

TEST_CASE("report: a folder without results is refused") {
  TempDir dir;
  const auto r = run_efsim("report --results '" + dir.path.string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir.path / "table1.csv").string() +
                     ": cannot read (is this an efsim experiment results folder?)\n");
  CHECK(run_efsim("report --results '" + (dir / "none").string() + "'").status == 2);
}

TEST_CASE("experiment: killed mid-way and resumed gives byte-identical trials.csv") {
  TempDir dir;
  const auto cfg = tiny_config(dir);
  const auto ref = run_efsim("experiment --quiet --jobs 1 --config '" + cfg + "' --out '" + (dir / "ref").string() + "'");
  REQUIRE_MESSAGE(ref.status == 0, ref.err);
  // Start a run, wait until its first training stage is on disk, then SIGTERM it.
  const std::string out = (dir / "killed").string();
  const std::string script =
      "'" + std::string(EFSIM_BINARY) + "' experiment --quiet --jobs 1 --config '" + cfg + "' --out '" + out +
      "' & pid=$!; i=0; while ! ls '" + out + "'/cache/training/*.hist >/dev/null 2>&1 && [ $i -lt 600 ]; do "
      "sleep 0.01; i=$((i+1)); done; kill -TERM $pid; wait $pid; echo status=$?";
  write_text(dir / "kill.sh", script + "\n");
  const int raw = std::system(("sh '" + (dir / "kill.sh").string() + "' > '" + (dir / "kill.log").string() + "' 2>&1").c_str());
  REQUIRE(WIFEXITED(raw));
  const std::string log = read_text(dir / "kill.log");
  INFO(log);
  CHECK(log.find("status=130") != std::string::npos);
  CHECK(log.find("interrupted; rerun the same command to resume") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(std::filesystem::path(out) / "trials.csv"));
  for (const auto& e : std::filesystem::recursive_directory_iterator(out))
    CHECK_MESSAGE(e.path().filename().string().find(".tmp-") == std::string::npos, e.path().string());
  const auto resumed = run_efsim("experiment --jobs 2 --config '" + cfg + "' --out '" + out + "'");
  REQUIRE_MESSAGE(resumed.status == 0, resumed.err);
  const auto run = nlohmann::json::parse(read_text(std::filesystem::path(out) / "run.json"));
  CHECK(run["stages"][0]["episodes_cached"].get<int>() >= 6);  // the finished environment was reused
  CHECK(read_text(std::filesystem::path(out) / "trials.csv") == read_text(dir / "ref" / "trials.csv"));
}

TEST_CASE("experiment: a bad config is refused with FILE:LINE: message and status 1") {
  TempDir dir;
  // The world exists (a missing one is the first error: its environments name the rest).
  write_text(dir / "w.xml", read_text(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml"));
  write_text(dir / "bad.xml", "<experiment>\n<world file='w.xml'/>\n<evaluation trials='0'/>\n</experiment>\n");
  const auto r = run_efsim("experiment --config '" + (dir / "bad.xml").string() + "' --out '" + (dir / "o").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err == "efsim: " + (dir / "bad.xml").string() +
                     ":3: <evaluation>: attribute 'trials': 0 is out of range [1, 1e+06]\n");
  CHECK_FALSE(std::filesystem::exists(dir / "o" / "trials.csv"));
  const auto u = run_efsim("experiment --trails 3");
  CHECK(u.status == 2);
}

// --solver pbvi through the whole experiment (issue 11): the point-based
// solver solves every cell's model, run.json names it, and the cache is keyed
// by the solver, so a qmdp run in the same folder runs every episode again
// instead of reusing the pbvi ones (and a second qmdp run reuses them all).
TEST_CASE("experiment: --solver pbvi runs every stage and is cached apart from qmdp") {
  TempDir dir;
  const auto cfg = tiny_config(dir);
  const std::string base = "experiment --quiet --jobs 2 --no-report --config '" + cfg + "' --out '" +
                           (dir / "res").string() + "' --solver ";
  const auto stages = [&] { return nlohmann::json::parse(read_text(dir.path / "res" / "run.json")); };
  const auto p = run_efsim(base + "pbvi");
  REQUIRE_MESSAGE(p.status == 0, p.err);
  auto run = stages();
  CHECK(run["solver"] == "pbvi");
  CHECK(run["stages"][0]["episodes_run"] == 18);
  CHECK(run["stages"][2]["episodes_run"] == 24);  // 8 cells x 3 trials
  const auto trials = read_text(dir.path / "res" / "trials.csv");
  CHECK(std::count(trials.begin(), trials.end(), '\n') == 25);

  const auto q = run_efsim(base + "qmdp");
  REQUIRE_MESSAGE(q.status == 0, q.err);
  run = stages();
  CHECK_FALSE(run.contains("solver"));  // qmdp's run.json is the one from before solvers existed
  CHECK(run["stages"][0]["episodes_run"] == 18);
  CHECK(run["stages"][0]["episodes_cached"] == 0);
  const auto q2 = run_efsim(base + "qmdp");
  REQUIRE_MESSAGE(q2.status == 0, q2.err);
  run = stages();
  CHECK(run["stages"][0]["episodes_run"] == 0);
  CHECK(run["stages"][0]["episodes_cached"] == 18);
  CHECK(run["stages"][2]["episodes_cached"] == 24);
}
