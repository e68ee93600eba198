// The experiment config: defaults are the paper's protocol; every bad input is
// refused with FILE:LINE: message.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/cli/cli_runner.h"
#include "tests/cli/hedge_world.h"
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

TEST_CASE("the shipped table1.xml is the paper's protocol") {
  const auto c = load_experiment_config(std::string(EFSIM_SOURCE_DIR) + "/worlds/table1.xml");
  CHECK(c.training_envs.size() == 18);
  CHECK(c.training_seeds.size() == 101);
  CHECK(c.training_seeds.back() == 100);
  CHECK(c.prior_count == 200);  // the paper's 2000 steps of 0.05 s, in 0.5 s steps (issue 9)
  REQUIRE(c.holdouts.size() == 1);
  CHECK(efsim::planner::environment_name(c.holdouts[0]) == "no-low-normal");
  CHECK(c.efforts == std::vector<int>{3, 6, 9, 12, 15});
  CHECK(c.trials == 15);
  CHECK(c.sigma == 1);
  CHECK(c.lengthscale == 1);
  CHECK(c.kernel == KernelChoice::fixed);
  CHECK(c.entire == EntireVariant::pooled);
  CHECK(c.world_file.filename() == "t_intersection.xml");
}

TEST_CASE("a minimal config takes every default") {
  TempDir dir;
  // The config's environments are its world's: w.xml is the shipped world.
  std::filesystem::copy_file(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", dir / "w.xml");
  write_text(dir / "c.xml", "<experiment><world file='w.xml'/></experiment>");
  const auto c = load_experiment_config(dir / "c.xml");
  CHECK(c.training_seeds.size() == 101);
  CHECK(c.trials == 15);
  CHECK(c.world_file == dir.path / "w.xml");
}

TEST_CASE("bad configs name file, line and field") {
  CHECK(load_error("<experiment>\n<world file='w.xml'>\n</experiment>") ==
        "c.xml:2: malformed XML (XML_ERROR_MISMATCHED_ELEMENT)");
  CHECK(load_error("<experiment>\n<world file='w.xml'/>\n<trainig/>\n</experiment>") ==
        "c.xml:3: unknown element <trainig>");
  CHECK(load_error("<experiment>\n<world file='w.xml'/>\n<evaluation trails='3'/>\n</experiment>") ==
        "c.xml:3: <evaluation>: unknown attribute 'trails'");
  CHECK(load_error("<experiment><world file='w.xml'/>\n\n<evaluation trials='-1'/></experiment>") ==
        "c.xml:3: <evaluation>: attribute 'trials': -1 is out of range [1, 1e+06]");
  CHECK(load_error("<experiment><world file='w.xml'/><training prior_count='nan'/></experiment>") ==
        "c.xml:1: <training>: attribute 'prior_count': not a number: 'nan'");
  CHECK(load_error("<experiment><world file='w.xml'/><training prior_count='0'/></experiment>") ==
        "c.xml:1: <training>: attribute 'prior_count': must be > 0");
  CHECK(load_error("<experiment><world file='w.xml'/><training seeds='5..2'/></experiment>") ==
        "c.xml:1: <training>: attribute 'seeds': bad seed range '5..2': want A..B or A,B,C");
  CHECK(load_error("<experiment><world file='w.xml'/><evaluation efforts='3,18'/></experiment>") ==
        "c.xml:1: <evaluation>: attribute 'efforts': '18' is not a training effort in 1..17");
  CHECK(load_error("<experiment><world file='w.xml'/><evaluation efforts='3,6,3'/></experiment>") ==
        "c.xml:1: <evaluation>: attribute 'efforts': '3' given twice");
  CHECK(load_error("<experiment><world file='w.xml'/><training environments='no-low-normal, no-low-normal'/>"
                   "</experiment>") ==
        "c.xml:1: <training>: attribute 'environments': 'no-low-normal' given twice");
  CHECK(load_error("<experiment><world file='w.xml'/><evaluation holdout='no-low-fast'/></experiment>")
            .rfind("c.xml:1: <evaluation>: attribute 'holdout': unknown environment 'no-low-fast'", 0) == 0);
  CHECK(load_error("<experiment/>") == "c.xml:1: <experiment> needs a <world file=\"...\"/>");
  CHECK(load_error("<config/>") == "c.xml:1: the root element must be <experiment>");
}

TEST_CASE("holdout all means every training environment, whatever the element order") {
  TempDir dir;
  // The config's environments are its world's: w.xml is the shipped world.
  std::filesystem::copy_file(std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml", dir / "w.xml");
  write_text(dir / "c.xml",
             "<experiment><world file='w.xml'/><evaluation holdout='all' efforts='1'/>"
             "<training environments='no-low-normal,yes-high-aggressive'/></experiment>");
  const auto c = load_experiment_config(dir / "c.xml");
  REQUIRE(c.holdouts.size() == 2);
  CHECK(efsim::planner::environment_name(c.holdouts[1]) == "yes-high-aggressive");
}

TEST_CASE("seed lists") {
  CHECK(parse_seed_list("0..3") == std::vector<std::uint64_t>{0, 1, 2, 3});
  CHECK(parse_seed_list("7, 2,9") == std::vector<std::uint64_t>{7, 2, 9});
  CHECK(parse_seed_list("0..1,5") == std::vector<std::uint64_t>{0, 1, 5});
  CHECK_THROWS_WITH(parse_seed_list("a..b"), "bad seed range 'a..b': want A..B or A,B,C");
  CHECK_THROWS_WITH(parse_seed_list(""), "bad seed range '': want A..B or A,B,C");
  CHECK(parse_seed_list("18446744073709551614..18446744073709551615") ==
        std::vector<std::uint64_t>{18446744073709551614ull, 18446744073709551615ull});
}

TEST_CASE("config: the environments are the world's") {
  TempDir dir;
  write_text(dir / "hedge.xml", efsim::test::hedge_world_text());
  write_text(dir / "c.xml",
             "<experiment>\n<world file='hedge.xml'/>\n<training environments='all'/>\n"
             "<evaluation holdout='truck-sparse-normal' efforts='1,17'/>\n</experiment>");
  const auto c = load_experiment_config(dir / "c.xml");
  CHECK(c.environments.describe() ==
        "visibility hedge|truck|open, density sparse|busy, behavior cautious|normal|aggressive");
  REQUIRE(c.training_envs.size() == 18);
  CHECK(c.environments.name(c.training_envs[0]) == "hedge-sparse-cautious");
  CHECK(c.environments.name(c.training_envs[17]) == "open-busy-aggressive");
  REQUIRE(c.holdouts.size() == 1);
  CHECK(c.environments.name(c.holdouts[0]) == "truck-sparse-normal");
  const std::string w = (dir / "hedge.xml").string();
  const auto error = [&](const std::string& xml) {
    write_text(dir / "c.xml", xml);
    try {
      load_experiment_config(dir / "c.xml");
    } catch (const std::exception& e) {
      const std::string msg = e.what();
      return msg.substr(msg.find("c.xml"));
    }
    return std::string("no error");
  };
  // A name of the paper's world that this world lacks.
  CHECK(error("<experiment>\n<world file='hedge.xml'/>\n<training environments='hedge-sparse-normal,no-low-normal'/>\n"
              "<evaluation holdout='hedge-sparse-normal' efforts='1'/>\n</experiment>") ==
        "c.xml:3: <training>: attribute 'environments': unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR "
        "with VIS hedge|truck|open, DENSITY sparse|busy, BEHAVIOR cautious|normal|aggressive (bad part 'no') in world " + w);
  CHECK(error("<experiment>\n<world file='hedge.xml'/>\n<evaluation holdout='hedge-med-normal'/>\n</experiment>") ==
        "c.xml:3: <evaluation>: attribute 'holdout': unknown environment 'hedge-med-normal': want VIS-DENSITY-BEHAVIOR "
        "with VIS hedge|truck|open, DENSITY sparse|busy, BEHAVIOR cautious|normal|aggressive (bad part 'med') in world " + w);
  // The paper's default holdout is not there: the config must name one.
  CHECK(error("<experiment>\n<world file='hedge.xml'/>\n</experiment>") ==
        "c.xml:1: <evaluation>: attribute 'holdout': the default holdout no-low-normal is not an environment of world " + w +
            " (visibility hedge|truck|open, density sparse|busy, behavior cautious|normal|aggressive): name one");
  // The most training effort is every environment but the holdout.
  write_text(dir / "small.xml", efsim::test::replace_once(efsim::test::hedge_world_text(),
                                                          "    <visibility name=\"open\"/>\n", ""));
  CHECK(error("<experiment>\n<world file='small.xml'/>\n<evaluation holdout='hedge-busy-normal' efforts='12'/>\n</experiment>") ==
        "c.xml:3: <evaluation>: attribute 'efforts': '12' is not a training effort in 1..11");
  // No world: refused before any environment name is read.
  CHECK(error("<experiment>\n<training environments='hedge-sparse-normal'/>\n</experiment>") ==
        "c.xml:1: <experiment> needs a <world file=\"...\"/>");
  CHECK(error("<experiment>\n<training environments='hedge-sparse-normal'/>\n<world/>\n</experiment>") ==
        "c.xml:3: <world>: attribute 'file' is required");
  // A missing world is refused before anything else, with its line.
  CHECK(error("<experiment>\n<training environments='all'/>\n<world file='nowhere.xml'/>\n</experiment>") ==
        "c.xml:3: <world>: attribute 'file': no file '" + (dir / "nowhere.xml").string() +
            "' (a relative path is relative to the config file)");
}
