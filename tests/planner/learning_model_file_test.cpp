// Model files: posterior mean by hand, byte-identical round trips, each bad-input class.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "planner/experience_filter.h"
#include "planner/model_file.h"
#include "tests/cli/cli_runner.h"

using namespace efsim::planner;
using efsim::test::TempDir;
using efsim::test::read_text;
using efsim::test::write_text;

namespace {

constexpr int kGo = 2;

ModelFile small_learned() {
  TransitionCounts m;
  m.add(0, kGo, 0, 1);  // state 0: before-before-yes-cautious-yes
  m.add(0, kGo, 1, 3);  // ego moves to "at"
  return ModelFile::learned("no-low-normal", m, 2.0);
}

std::string parse_error(const std::string& text) {
  try {
    model_from_json_text(text, "m.json");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

std::string with(nlohmann::json j) { return j.dump(); }

}  // namespace

TEST_CASE("learning: posterior mean by hand with prior_count 2") {
  const auto T = transition_table(small_learned());
  // Prior row (0, go): ego and rival stay 0.8 / move 0.2, blocking stays 0.8,
  // aggressiveness and line of sight fixed: T_prior(0|0,go) = 0.512, T_prior(1|0,go) = 0.128.
  // Posterior mean: (2·T_prior + m) / (2 + 4).
  CHECK(T[kGo].at(0, 0) == doctest::Approx((2 * 0.512 + 1) / 6));  // 0.33733
  CHECK(T[kGo].at(0, 1) == doctest::Approx((2 * 0.128 + 3) / 6));  // 0.54267
  CHECK(T[kGo].at(0, 4) == doctest::Approx(2 * 0.128 / 6));        // rival to "at", no counts
  CHECK(T[kGo].at(0, 2) == 0);                                       // ego cannot jump to inside
  double sum = 0;
  for (const auto& e : T[kGo].row(0)) sum += e.p;
  CHECK(sum == doctest::Approx(1).epsilon(1e-12));
  // A row without counts is the prior's.
  const auto prior = make_stop_uncontrolled().T;
  CHECK(T[0].at(5, 5) == doctest::Approx(prior[0].at(5, 5)));
  // to_pomdp gives a valid POMDP carrying this T.
  const auto p = to_pomdp(small_learned());
  CHECK(p.T[kGo].at(0, 1) == doctest::Approx(0.5426666666666667));
  CHECK(p.discount == 0.95);
}

TEST_CASE("learning: learned model files round-trip byte-identically") {
  TempDir dir;
  const auto m = small_learned();
  const std::string text = model_to_json_text(m);
  CHECK(text.find("\"kind\": \"learned\"") != std::string::npos);
  CHECK(text.find("    [0,2,1,3]") != std::string::npos);
  save_model((dir / "a.json").string(), m);
  const auto back = load_model((dir / "a.json").string());
  CHECK(back.counts == m.counts);
  CHECK(back.prior_count == 2);
  CHECK(back.env == "no-low-normal");
  CHECK(back.coordinates == EnvPoint{0, 5, 2});
  save_model((dir / "b.json").string(), back);
  CHECK(read_text(dir / "a.json") == read_text(dir / "b.json"));
  CHECK(!std::filesystem::exists(dir / "a.json.tmp"));
  // Non-integer counts survive with full precision.
  TransitionCounts c;
  c.add(7, 1, 8, 0.1);
  const auto frac = ModelFile::learned("yes-high-aggressive", c, 2000);
  CHECK(model_from_json_text(model_to_json_text(frac), "x").counts.at(7, 1, 8) == 0.1);
}

TEST_CASE("learning: filtered model files round-trip byte-identically") {
  TransitionCounts c1, c2;
  c1.add(0, 2, 1, 5);
  c2.add(3, 0, 3, 2);
  const std::vector<ModelFile> src{ModelFile::learned("no-low-cautious", c1, 10),
                                   ModelFile::learned("yes-high-normal", c2, 10)};
  const auto r = experience_filter(src, "no-low-normal", {});
  const std::string text = model_to_json_text(r.model);
  const auto back = model_from_json_text(text, "f.json");
  CHECK(back.kind == ModelFile::Kind::filtered);
  CHECK(back.method == "gaussian");
  REQUIRE(back.sources.size() == 2);
  CHECK(back.sources[1].name == "yes-high-normal");
  CHECK(back.sources[0].weight == r.weights[0]);
  CHECK(back.T[2].at(0, 1) == r.model.T[2].at(0, 1));
  CHECK(model_to_json_text(back) == text);
}

TEST_CASE("learning: every filter method's model file loads back (explicit included)") {
  TransitionCounts c1, c2;
  c1.add(0, 2, 1, 5);
  c2.add(3, 0, 3, 2);
  const std::vector<ModelFile> src{ModelFile::learned("no-low-normal", c1, 10),
                                   ModelFile::learned("yes-high-normal", c2, 10)};
  for (auto m : {FilterMethod::gaussian, FilterMethod::nearest, FilterMethod::inverse_distance,
                 FilterMethod::entire_pooled, FilterMethod::entire_mean, FilterMethod::explicit_training}) {
    CAPTURE(filter_method_name(m));
    FilterOptions o;
    o.method = m;
    const auto r = experience_filter(src, "no-low-normal", o);
    const std::string text = model_to_json_text(r.model);
    const auto back = model_from_json_text(text, "f.json");
    CHECK(back.method == filter_method_name(m));
    CHECK(model_to_json_text(back) == text);
  }
}

TEST_CASE("learning: bad learned model files are errors naming the line or the field") {
  const auto good = nlohmann::json::parse(model_to_json_text(small_learned()));
  CHECK(parse_error("{\n  \"kind\": \"learned\",\n  oops\n}").find("m.json:3: malformed JSON") == 0);
  auto j = good;
  j["colour"] = 1;
  CHECK(parse_error(with(j)) == "m.json: colour: unknown key in a learned model");
  j = good;
  j["T"] = nlohmann::json::array();
  CHECK(parse_error(with(j)) == "m.json: T: unknown key in a learned model");
  j = good;
  j["counts"][0] = {0, 2, 0, -1};
  CHECK(parse_error(with(j)) == "m.json: counts[0].m: negative count -1");
  j["counts"][0] = {192, 2, 0, 1};
  CHECK(parse_error(with(j)) == "m.json: counts[0].s: 192 out of range 0..191");
  j["counts"][0] = {0, 3, 0, 1};
  CHECK(parse_error(with(j)) == "m.json: counts[0].a: 3 out of range 0..2");
  j["counts"][0] = {0, 2, -1, 1};
  CHECK(parse_error(with(j)) == "m.json: counts[0].s': -1 out of range 0..191");
  j["counts"][0] = {0, 2, 0, nullptr};  // what a NaN becomes in JSON
  CHECK(parse_error(with(j)) == "m.json: counts[0].m: want a number, got null");
  j["counts"][0] = {0, 2, 1};
  CHECK(parse_error(with(j)) == "m.json: counts[0]: want 4 elements, got 3");
  j = good;
  j["params"]["foo"] = 1;
  CHECK(parse_error(with(j)) == "m.json: params: unknown key 'foo'");
  j = good;
  j["params"]["pos_stays"] = 1.5;
  CHECK(parse_error(with(j)).find("m.json: params: ") == 0);
  j = good;
  j["env"] = "x";
  CHECK(parse_error(with(j)).find("m.json: env: unknown environment 'x'") == 0);
  j = good;
  j["coordinates"] = {1, 5, 2};
  CHECK(parse_error(with(j)) == "m.json: coordinates: [1,5,2] do not match env 'no-low-normal'");
  j = good;
  j["prior_count"] = 0;
  CHECK(parse_error(with(j)) == "m.json: prior_count: must be > 0");
  j = good;
  j["kind"] = "guessed";
  CHECK(parse_error(with(j)) == "m.json: kind: 'guessed' (want learned|filtered)");
}

TEST_CASE("learning: bad filtered model files are errors naming the field") {
  TransitionCounts c;
  c.add(0, 2, 1, 5);
  const std::vector<ModelFile> src{ModelFile::learned("no-low-cautious", c, 10),
                                   ModelFile::learned("yes-high-normal", c, 10)};
  const auto good = nlohmann::json::parse(model_to_json_text(experience_filter(src, "no-low-normal", {}).model));
  // T[0] is the row of state 0 under stop: the ego stays, the rival moves
  // (0.8/0.2) and blocking flips (0.8/0.2): 0.64 + 0.16 + 0.16 + 0.04.
  REQUIRE(good["T"][0][0] == 0);
  REQUIRE(good["T"][0][1] == 0);
  REQUIRE(good["T"][0][2].size() == 4);
  CHECK(good["T"][0][2][0][1].get<double>() == doctest::Approx(0.64));
  auto j = good;
  j["T"][0][2][0][1] = 1.5;
  CHECK(parse_error(with(j)) == "m.json: T[0].entries[0].p: probability 1.5 outside [0,1]");
  j["T"][0][2][0][1] = 0.54;
  CHECK(parse_error(with(j)) ==
        "m.json: T[0]: row of state 0 (before-before-yes-cautious-yes), action stop sums to 0.900000 (want 1)");
  j["T"][0][2][0][1] = nullptr;
  CHECK(parse_error(with(j)) == "m.json: T[0].entries[0].p: want a number, got null");
  j["T"][0][2][0] = {192, 1};
  CHECK(parse_error(with(j)) == "m.json: T[0].entries[0].s': 192 out of range 0..191");
  j = good;
  j["T"].erase(0);
  CHECK(parse_error(with(j)) == "m.json: T: missing the row of state 0 (before-before-yes-cautious-yes), action stop");
  j = good;
  j["sources"][0]["weight"] = 0.9;
  CHECK(parse_error(with(j)).find("m.json: sources: weights sum to") == 0);
  j = good;
  j["lengthscales"] = {-1};
  CHECK(parse_error(with(j)) == "m.json: lengthscales[0]: must be > 0");
  j = good;
  j["counts"] = nlohmann::json::array();
  CHECK(parse_error(with(j)) == "m.json: counts: unknown key in a filtered model");
  j = good;
  j["method"] = "magic";
  CHECK(parse_error(with(j)) == "m.json: method: unknown method 'magic'");
}

namespace {
EnvironmentSpace hedge_space() {
  return EnvironmentSpace::from_world({"hedge", "truck", "open"}, {{"sparse", 3}, {"busy", 10}},
                                      {"cautious", "normal", "aggressive"});
}
}  // namespace

TEST_CASE("model file: another world's model records its environments, the paper's does not") {
  CHECK(model_to_json_text(small_learned()).find("\"environments\"") == std::string::npos);
  TransitionCounts m;
  m.add(0, kGo, 1, 3);
  const auto model = ModelFile::learned(hedge_space(), "truck-busy-normal", m, 2.0);
  CHECK(model.coordinates == EnvPoint{1, 10, 2});
  const std::string text = model_to_json_text(model);
  CHECK(text.find("\"environments\": {\"visibility\":[[\"hedge\",0],[\"truck\",1],[\"open\",2]],\"density\":[[\"sparse\",3],"
                  "[\"busy\",10]],\"behavior\":[[\"cautious\",1],[\"normal\",2],[\"aggressive\",3]]}") != std::string::npos);
  const auto back = model_from_json_text(text, "m.json");
  CHECK(back.space == hedge_space());
  CHECK(back.env == "truck-busy-normal");
  CHECK(model_to_json_text(back) == text);
  CHECK_THROWS_WITH_AS(ModelFile::learned(hedge_space(), "no-low-normal", m),
                       "unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, "
                       "DENSITY sparse|busy, BEHAVIOR cautious|normal|aggressive (bad part 'no')",
                       std::invalid_argument);
  // The filter's target is named in the sources' space; the result records it.
  const std::vector<ModelFile> sources{model, ModelFile::learned(hedge_space(), "hedge-sparse-cautious", m, 2.0)};
  const auto f = experience_filter(sources, "open-busy-aggressive", {});
  CHECK(f.model.space == hedge_space());
  CHECK(f.model.coordinates == EnvPoint{2, 10, 3});
  CHECK(model_from_json_text(model_to_json_text(f.model), "f.json").space == hedge_space());
  CHECK_THROWS_WITH_AS(experience_filter(sources, "no-low-normal", {}),
                       "unknown environment 'no-low-normal': want VIS-DENSITY-BEHAVIOR with VIS hedge|truck|open, "
                       "DENSITY sparse|busy, BEHAVIOR cautious|normal|aggressive (bad part 'no')",
                       std::invalid_argument);
  // Sources of two worlds have no common coordinates.
  const std::vector<ModelFile> mixed{model, small_learned()};
  CHECK_THROWS_WITH_AS(experience_filter(mixed, "truck-busy-normal", {}),
                       "experience filter: source 'no-low-normal' was learned in a world whose environments are "
                       "visibility no|yes, density low|med|high, behavior cautious|normal|aggressive, but source "
                       "'truck-busy-normal' in one whose are visibility hedge|truck|open, density sparse|busy, "
                       "behavior cautious|normal|aggressive",
                       std::invalid_argument);
}

TEST_CASE("model file: a bad environments record names its field") {
  TransitionCounts m;
  m.add(0, kGo, 1, 3);
  const auto good = nlohmann::json::parse(model_to_json_text(ModelFile::learned(hedge_space(), "truck-busy-normal", m, 2.0)));
  auto j = good;
  j["environments"] = 3;
  CHECK(parse_error(with(j)) == "m.json: environments: want an object {visibility, density, behavior}");
  j = good;
  j["environments"].erase("density");
  CHECK(parse_error(with(j)) == "m.json: environments.density: missing");
  j = good;
  j["environments"]["weather"] = nlohmann::json::array();
  CHECK(parse_error(with(j)) == "m.json: environments: unknown key 'weather'");
  j = good;
  j["environments"]["density"][1] = {"busy", 3};
  CHECK(parse_error(with(j)) ==
        "m.json: environments: density 'busy': coordinate 3 is another value's too (the filter could not tell them apart)");
  j = good;
  j["environments"]["visibility"][0] = {"hedge"};
  CHECK(parse_error(with(j)) == "m.json: environments.visibility[0]: want 2 elements, got 1");
  // A model of the hedge world read as if it were the paper's: its env is not there.
  j = good;
  j.erase("environments");
  CHECK(parse_error(with(j)).find("m.json: env: unknown environment 'truck-busy-normal': want VIS-DENSITY-BEHAVIOR with "
                                  "VIS no|yes") == 0);
  // The coordinates must be the recorded space's.
  j = good;
  j["coordinates"] = {1, 15, 2};
  CHECK(parse_error(with(j)) == "m.json: coordinates: [1,15,2] do not match env 'truck-busy-normal'");
}
