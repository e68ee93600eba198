// efsim experiment with issue 9's settings: a decision period that is no
// multiple of the world's dt is refused before anything runs; run.json
// reports the time scale, the count source and the training data's mix.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_runner.h"

using efsim::test::TempDir;
using efsim::test::run_efsim;
using efsim::test::write_text;

namespace {
std::string world() { return std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml"; }
std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("experiment: bad decision period is exit 1 naming the config, run.json has the training mix") {
  TempDir dir;
  write_text(dir / "bad.xml", "<experiment>\n<world file=\"" + world() + "\" decision_period_s=\"0.12\"/>\n</experiment>\n");
  const auto bad = run_efsim("experiment --quiet --config '" + (dir / "bad.xml").string() + "' --out '" +
                             (dir / "r").string() + "'");
  CHECK(bad.status == 1);
  CHECK(bad.err == "efsim: " + (dir / "bad.xml").string() +
                       ": <world> <modia> attribute 'decision_period_s': 0.120000 is not a whole multiple of "
                       "<episode dt_s> 0.050000\n");
  CHECK_FALSE(std::filesystem::exists(dir / "r" / "trials.csv"));

  write_text(dir / "ok.xml", "<experiment>\n<world file=\"" + world() +
                                 "\" decision_period_s=\"0.5\"/>\n<training environments=\"no-low-normal,yes-med-normal\" "
                                 "seeds=\"0..2\" count=\"belief\" exploration=\"0.5\"/>\n<evaluation efforts=\"1\" "
                                 "trials=\"2\"/>\n</experiment>\n");
  const auto ok = run_efsim("experiment --quiet --no-report --jobs 2 --config '" + (dir / "ok.xml").string() +
                            "' --out '" + (dir / "r").string() + "'");
  REQUIRE_MESSAGE(ok.status == 0, ok.err);
  CHECK(ok.out.find("every holdout: efsim experiment --holdout all --trials 30") != std::string::npos);
  const auto run = nlohmann::json::parse(read_all(dir / "r" / "run.json"));
  CHECK(run["decision_period_s"] == 0.5);
  CHECK(run["count"] == "belief");
  CHECK(run["exploration"] == 0.5);
  const auto& mix = run["training_data"];
  const double sum = mix["action_share"]["stop"].get<double>() + mix["action_share"]["edge"].get<double>() +
                     mix["action_share"]["go"].get<double>();
  CHECK(sum == doctest::Approx(1.0));
  CHECK(mix["action_share"]["edge"].get<double>() > 0.05);  // half the released steps explore
  CHECK(mix["transitions"].get<double>() > 0);
  // The conflict metrics reach the table.
  const std::string csv = read_all(dir / "r" / "table1.csv");
  CHECK(csv.substr(0, csv.find('\n')).find(",min_ttc_mean,min_ttc_std,min_pet_mean,min_pet_std") != std::string::npos);
  const std::string md = read_all(dir / "r" / "table1.md");
  CHECK(md.find("| timeout | min TTC (s) | min PET (s) |") != std::string::npos);
  CHECK(md.find("| Prior (no learning) | − |") != std::string::npos);
}
