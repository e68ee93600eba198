// plot with several --episode (the Fig. 2 overlay) and policy-map with
// several panels (Fig. 4): the figure files in each --format, and the
// label-count errors with their exact message.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>

#include "render/image.h"
#include "tests/cli/cli_runner.h"

using efsim::test::read_text;
using efsim::test::run_efsim;
using efsim::test::TempDir;
using efsim::test::write_text;

namespace {
const std::string kTrace =
    "t,x,y,yaw,speed,accel,ego_pos,action,visibility,num_dcs,nearest_rival_distance\n"
    "0.00,1.75,-30,1.5708,5.0,0.0,before,go,0.10,0,inf\n"
    "0.05,1.75,-29.75,1.5708,0.0,-1.0,at,stop,0.12,1,25.5\n"
    "0.10,1.75,-29.5,1.5708,0.0,0.0,at,stop,0.30,1,24.0\n"
    "0.15,1.75,-29.3,1.5708,1.0,0.5,inside,go,0.50,1,23.0\n"
    "0.20,1.75,-29.1,1.5708,2.0,0.5,after,go,0.90,0,\n";
}

TEST_CASE("plot --episode A --episode B overlays both in profiles.{png,svg,pdf}") {
  TempDir tmp;
  for (const char* e : {"a", "b"}) {
    std::filesystem::create_directories(tmp.path / e);
    write_text(tmp.path / e / "trace.csv", kTrace);
    write_text(tmp.path / e / "episode.json", R"({"env":"no-low-normal","seed":7,"outcome":"goal"})");
  }
  const std::string eps = " --episode '" + (tmp.path / "a").string() + "' --episode '" + (tmp.path / "b").string() + "'";
  const auto r = run_efsim("plot" + eps + " --label before --label after --out '" + (tmp.path / "f").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(read_text(tmp.path / "f" / "profiles.svg").find("<svg") != std::string::npos);
  CHECK(read_text(tmp.path / "f" / "profiles.pdf").rfind("%PDF", 0) == 0);
  CHECK(efsim::render::read_png(tmp.path / "f" / "profiles.png").width == 2 * 634);
  CHECK(!std::filesystem::exists(tmp.path / "f" / "speed_profile.svg"));  // single-episode SVGs only for one
  const auto bad = run_efsim("plot" + eps + " --label before --out '" + (tmp.path / "g").string() + "'");
  CHECK(bad.status == 1);
  CHECK(bad.err == "efsim: --label: 1 labels for 2 episodes\n");
  CHECK(run_efsim("plot" + eps + " --format gif --out '" + (tmp.path / "g").string() + "'").status == 1);
  // --format png only: no SVG, no PDF.
  REQUIRE(run_efsim("plot" + eps + " --format png --out '" + (tmp.path / "h").string() + "'").status == 0);
  CHECK(std::filesystem::exists(tmp.path / "h" / "profiles.png"));
  CHECK(!std::filesystem::exists(tmp.path / "h" / "profiles.svg"));
}

TEST_CASE("policy-map: the figure is sized per panel, and --label must match the panels") {
  TempDir tmp;
  // One panel (the prior) with its label; two-panel layout: tests/render/policy_figure_test.cpp.
  const auto r = run_efsim("policy-map --prior --resolution 10 --label 'occluded' --out '" +
                           (tmp.path / "one").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.out.find("occluded: stop") != std::string::npos);
  const auto one = efsim::render::read_png(tmp.path / "one" / "policy_map.png");
  CHECK(one.width == 2 * (58 + 240 + 16 + 86));
  const auto bad = run_efsim("policy-map --prior --label a --label b --out '" + (tmp.path / "x").string() + "'");
  CHECK(bad.status == 1);
  CHECK(bad.err == "efsim: --label: 2 labels for 1 panels\n");
}

TEST_CASE("policy-map: --los and --aggr default to each model's environment, flags override") {
  TempDir tmp;
  const std::string world = std::string(EFSIM_SOURCE_DIR) + "/worlds/t_intersection.xml";
  REQUIRE(run_efsim("generate --world '" + world + "' --env yes-high-aggressive --seeds 0..2 --out '" +
                    (tmp.path / "gen").string() + "'").status == 0);
  const auto model = tmp.path / "m.json";
  REQUIRE(run_efsim("learn --histories '" + (tmp.path / "gen").string() + "' --env yes-high-aggressive --out '" +
                    model.string() + "'").status == 0);
  const auto r = run_efsim("policy-map --prior --model '" + model.string() + "' --resolution 10 --format svg --out '" +
                           (tmp.path / "pm").string() + "'");
  REQUIRE_MESSAGE(r.status == 0, r.err);
  CHECK(r.out.find("prior: los no, rival normal: stop") != std::string::npos);
  CHECK(r.out.find("m.json: los yes, rival aggressive: stop") != std::string::npos);
  CHECK(std::filesystem::exists(tmp.path / "pm" / "policy_map_2.csv"));
  CHECK(!std::filesystem::exists(tmp.path / "pm" / "policy_map.png"));  // --format svg only
  const auto o = run_efsim("policy-map --model '" + model.string() + "' --los no --resolution 10 --format svg --out '" +
                           (tmp.path / "pm2").string() + "'");
  REQUIRE_MESSAGE(o.status == 0, o.err);
  CHECK(o.out.find("m.json: los no, rival aggressive: stop") != std::string::npos);
}
