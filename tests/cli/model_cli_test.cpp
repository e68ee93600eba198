// End-to-end tests of `efsim model export|solve|info`: outputs checked by
// reading them back, errors by exit status and message prefix.
#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>

#include "planner/pomdp_file.h"
#include "planner/stop_uncontrolled.h"
#include "tests/cli/cli_runner.h"
#include "tests/cli/tiger_pomdp.h"

using namespace efsim::test;

namespace {

std::vector<double> alpha_line(const std::string& text, int vector) {
  std::istringstream in(text);
  std::string line;
  int k = -1;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    ++k;
    if (k == 2 * vector + 1) {
      std::istringstream vals(line);
      std::vector<double> out;
      double v;
      while (vals >> v) out.push_back(v);
      return out;
    }
  }
  return {};
}
}  // namespace

TEST_CASE("cli: model export writes the prior model, with --params applied") {
  TempDir tmp;
  auto r = run_efsim("model export --out '" + (tmp / "su.pomdp").string() + "'");
  REQUIRE(r.status == 0);
  const auto m = efsim::planner::read_pomdp_file((tmp / "su.pomdp").string());
  CHECK(m.num_states() == 192);
  CHECK(m.state_names[49] == "at-before-no-normal-yes");
  CHECK(m.reward(49, 0) == -100);
  write_text(tmp / "p.json", R"({"reward_stop": -7, "pos_stays": 0.5})");
  r = run_efsim("model export --params '" + (tmp / "p.json").string() + "' --out '" +
                (tmp / "p.pomdp").string() + "'");
  REQUIRE(r.status == 0);
  const auto q = efsim::planner::read_pomdp_file((tmp / "p.pomdp").string());
  CHECK(q.reward(49, 0) == -7);
  CHECK(q.T[0].at(49, 49) == doctest::Approx(0.5 * 0.8));
  std::filesystem::remove(tmp / "p.pomdp");
  write_text(tmp / "bad.json", R"({"reward_stop": -7, "pos_stay": 0.5})");
  r = run_efsim("model export --params '" + (tmp / "bad.json").string() + "' --out '" +
                (tmp / "p.pomdp").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err.find("bad.json: params: unknown key 'pos_stay'") != std::string::npos);
  write_text(tmp / "broken.json", "{\n\"reward_stop\": \n}");
  r = run_efsim("model export --params '" + (tmp / "broken.json").string() + "' --out '" +
                (tmp / "p.pomdp").string() + "'");
  CHECK(r.status == 1);
  CHECK(r.err.find("broken.json:3: malformed JSON") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(tmp / "p.pomdp"));
  r = run_efsim("model export");
  CHECK(r.status == 2);
  CHECK(r.err.find("--out") != std::string::npos);
  r = run_efsim("model export --out x.pomdp --bogus");
  CHECK(r.status == 2);
}

TEST_CASE("cli: model solve writes QMDP alpha vectors in .alpha format") {
  TempDir tmp;
  write_text(tmp / "tiny.pomdp", kTigerPomdp);
  auto r = run_efsim("model solve --pomdp '" + (tmp / "tiny.pomdp").string() + "' --out '" +
                     (tmp / "tiny.alpha").string() + "'");
  REQUIRE(r.status == 0);
  CHECK(r.err.find("iterations, residual") != std::string::npos);
  const std::string text = read_text(tmp / "tiny.alpha");
  CHECK(text.rfind("0\n", 0) == 0);
  const auto listen = alpha_line(text, 0), left = alpha_line(text, 1), right = alpha_line(text, 2);
  REQUIRE(listen.size() == 2);
  CHECK(std::abs(listen[0] - 189) < 1e-3);
  CHECK(std::abs(left[0] - 90) < 1e-3);
  CHECK(std::abs(right[0] - 200) < 1e-3);
  CHECK(std::abs(right[1] - 90) < 1e-3);
  r = run_efsim("model solve --pomdp '" + (tmp / "tiny.pomdp").string() + "'");
  CHECK(r.status == 2);
}

TEST_CASE("cli: model info prints sizes, nonzeros and the start action") {
  TempDir tmp;
  write_text(tmp / "tiny.pomdp", kTigerPomdp);
  auto r = run_efsim("model info --pomdp '" + (tmp / "tiny.pomdp").string() + "'");
  REQUIRE(r.status == 0);
  CHECK(r.out.find("states: 2\nactions: 3\nobservations: 2\n") != std::string::npos);
  CHECK(r.out.find("T nonzeros: 10\nZ nonzeros: 12\ndiscount: 0.94999999999999996\n") != std::string::npos);
  CHECK(r.out.find("QMDP action at start: listen\n") != std::string::npos);
  const auto at = r.out.find("value open-left: ");
  REQUIRE(at != std::string::npos);
  CHECK(std::abs(std::stod(r.out.substr(at + 17)) - 145) < 1e-3);  // (90 + 200) / 2
}

TEST_CASE("cli: malformed .pomdp files fail with status 1 and FILE:LINE") {
  TempDir tmp;
  const std::string head = "discount: 0.9\nvalues: reward\nstates: 2\nactions: 1\nobservations: 2\n";
  const std::pair<std::string, std::string> cases[] = {
      {"T: 0 : 0\n0.5\n", ":7: T: want 2 probabilities, got 1"},
      {"T: 0 : nowhere : 0 1\n", ":6: unknown state 'nowhere'"},
      {"start: 0.5 0.25 0.25\n", ":6: start: want 2 probabilities, got 3"},
      {"T: 0 : 0\n0.5 0.4\nT: 0 : 1 : 1 1\nO: * uniform\n", ":6: T: action 0 (0), state 0 (0): row sums to 0.9 (want 1 within 1e-05)"},
      {"T: 0 : 0 : 1 0.x\n", ":6: bad number '0.x'"},
  };
  int k = 0;
  for (const auto& [body, message] : cases) {
    const auto path = tmp / ("bad" + std::to_string(k++) + ".pomdp");
    write_text(path, head + body);
    for (const std::string& cmd : {"model info --pomdp '" + path.string() + "'",
                                  "model solve --pomdp '" + path.string() + "' --out '" +
                                      (tmp / "x.alpha").string() + "'"}) {
      const auto r = run_efsim(cmd);
      CHECK(r.status == 1);
      CHECK(r.err == "efsim: " + path.string() + message + "\n");
    }
  }
  CHECK_FALSE(std::filesystem::exists(tmp / "x.alpha"));
  const auto r = run_efsim("model info --pomdp '" + (tmp / "missing.pomdp").string() + "'");
  CHECK(r.status == 2);  // CLI11 ExistingFile check: a usage error
}
