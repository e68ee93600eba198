// Issue 9's config attributes: the shipped table1.xml (one time scale) and
// table1-paper.xml (the paper's exact preset), and every bad value refused
// with FILE:LINE: message.
#include <doctest/doctest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tools/experiment/config.h"

using namespace efsim::experiment;
using efsim::test::TempDir;
using efsim::test::write_text;

namespace {
std::string load_error(const std::string& xml) {
  TempDir dir;
  // The config's environments are its world's: w.xml is the shipped world.
  std::filesystem::copy_file(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", dir / "w.xml");
  write_text(dir / "c.xml", xml);
  try {
    load_experiment_config(dir / "c.xml");
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    return msg.substr(msg.find("c.xml"));
  }
  return "no error";
}
}  // namespace

TEST_CASE("table1.xml: decision period 0.5 s, belief counting, exploration 0.1, table1-paper.xml: the paper") {
  const auto c = load_experiment_config(std::string(EFSIM_SOURCE_DIR) + "/worlds/table1.xml");
  CHECK(c.decision_period_s == 0.5);
  CHECK(c.count == efsim::planner::CountSource::belief);
  CHECK(c.exploration == 0.1);
  CHECK(c.coverage_aware);
  const auto p = load_experiment_config(std::string(EFSIM_SOURCE_DIR) + "/worlds/table1-paper.xml");
  CHECK(p.decision_period_s == 0);
  CHECK(p.count == efsim::planner::CountSource::observation);
  CHECK(p.exploration == 0);
  CHECK_FALSE(p.coverage_aware);
  CHECK(p.prior_count == 2000);
  CHECK(c.prior_count == 200);  // the same 100 s of driving per row at the 0.5 s step
  CHECK(p.prior_step_s == 0);
  CHECK(c.prior_step_s == 0);
  CHECK(p.efforts == c.efforts);
  // Left out: the paper's values (the world's own period).
  const TempDir dir;
  // The config's environments are its world's: w.xml is the shipped world.
  std::filesystem::copy_file(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", dir / "w.xml");
  write_text(dir / "m.xml", "<experiment><world file=\"w.xml\"/></experiment>");
  const auto m = load_experiment_config(dir / "m.xml");
  CHECK(m.decision_period_s < 0);
  CHECK(m.count == efsim::planner::CountSource::observation);
  CHECK(m.exploration == 0);
}

TEST_CASE("bad count, exploration, coverage_aware and decision period values name the line") {
  CHECK(load_error("<experiment>\n<world file=\"w.xml\"/>\n<training count=\"state\"/>\n</experiment>") ==
        "c.xml:3: <training>: attribute 'count': 'state': want observation or belief");
  CHECK(load_error("<experiment>\n<world file=\"w.xml\"/>\n<training exploration=\"1.5\"/>\n</experiment>") ==
        "c.xml:3: <training>: attribute 'exploration': 1.5 is out of range [0, 1]");
  CHECK(load_error("<experiment>\n<world file=\"w.xml\"/>\n<experience_filter coverage_aware=\"yes\"/>\n</experiment>") ==
        "c.xml:3: <experience_filter>: attribute 'coverage_aware': want true or false");
  CHECK(load_error("<experiment>\n<world file=\"w.xml\" decision_period_s=\"-1\"/>\n</experiment>") ==
        "c.xml:2: <world>: attribute 'decision_period_s': -1 is out of range [0, 60]");
  CHECK(load_error("<experiment>\n<world file=\"w.xml\"/>\n<training prior_step_s=\"-0.5\"/>\n</experiment>") ==
        "c.xml:3: <training>: attribute 'prior_step_s': -0.5 is out of range [0, 60]");
  CHECK(load_error("<experiment>\n<world file=\"w.xml\"/>\n<training prior_step_s=\"half\"/>\n</experiment>") ==
        "c.xml:3: <training>: attribute 'prior_step_s': not a number: 'half'");
}
