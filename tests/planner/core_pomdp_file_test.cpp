// .pomdp reading (every entry form, wildcards, overrides, reward reduction),
// write -> read round trips, and every malformed-input class with its message.
#include <doctest/doctest.h>

#include <stdexcept>

#include "planner/alpha_file.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"

using namespace efsim::planner;

namespace {
void check_identical(const Pomdp& a, const Pomdp& b) {
  CHECK(a.state_names == b.state_names);
  CHECK(a.action_names == b.action_names);
  CHECK(a.observation_names == b.observation_names);
  CHECK(a.discount == b.discount);
  CHECK(a.R == b.R);
  CHECK(a.start == b.start);
  REQUIRE(a.T.size() == b.T.size());
  for (std::size_t k = 0; k < a.T.size(); ++k) {
    CHECK(a.T[k].row_start == b.T[k].row_start);
    CHECK(a.Z[k].row_start == b.Z[k].row_start);
    bool same = a.T[k].entries.size() == b.T[k].entries.size() &&
                a.Z[k].entries.size() == b.Z[k].entries.size();
    for (std::size_t i = 0; same && i < a.T[k].entries.size(); ++i)
      same = a.T[k].entries[i].col == b.T[k].entries[i].col && a.T[k].entries[i].p == b.T[k].entries[i].p;
    for (std::size_t i = 0; same && i < a.Z[k].entries.size(); ++i)
      same = a.Z[k].entries[i].col == b.Z[k].entries[i].col && a.Z[k].entries[i].p == b.Z[k].entries[i].p;
    CHECK(same);
  }
}

// A tiny 2-state / 2-action / 2-observation problem in every entry form.
const char* kFixture = R"(# fixture: every entry form
discount: 0.9
values: cost
states: left right
actions: listen open
observations: hear-left hear-right
start include: right

T: listen
identity
T: open
uniform
T: open : right       # row form overrides the matrix
0.25 0.75
T: open : left : * 0.5

O: * : *
0.5 0.5
O: listen : left : hear-left 0.8
O: listen : left : hear-right 0.2
O: 0 : 1
0.3 0.7

R: * : * : * : * 1
R: open : left : * : * 100   # later lines override earlier ones
R: listen : left : left : hear-left 10
)";
}  // namespace

TEST_CASE("core: .pomdp reader handles every entry form, wildcards and overrides") {
  const Pomdp m = parse_pomdp(kFixture, "fixture.pomdp");
  CHECK(m.state_names == std::vector<std::string>{"left", "right"});
  CHECK(m.discount == 0.9);
  CHECK(m.start == std::vector<double>{0, 1});
  CHECK(m.T[0].at(0, 0) == 1);
  CHECK(m.T[0].at(0, 1) == 0);
  CHECK(m.T[1].at(1, 0) == 0.25);
  CHECK(m.T[1].at(1, 1) == 0.75);
  CHECK(m.T[1].at(0, 1) == 0.5);
  CHECK(m.Z[0].at(0, 0) == 0.8);
  CHECK(m.Z[0].at(1, 1) == 0.7);
  CHECK(m.Z[1].at(0, 1) == 0.5);
  // values: cost negates. R(left, listen): T(left|left)=1, Z(hear-left)=0.8 -> 0.8*10 + 0.2*1.
  CHECK(m.reward(0, 0) == doctest::Approx(-8.2));
  CHECK(m.reward(1, 0) == -1);
  CHECK(m.reward(0, 1) == -100);
  CHECK(m.reward(1, 1) == -1);
}

TEST_CASE("core: .pomdp start forms") {
  const std::string head = "discount: 0.5\nvalues: reward\nstates: 3\nactions: 1\nobservations: 1\n";
  const std::string tail = "T: * identity\nO: * uniform\n";
  CHECK(parse_pomdp(head + tail, "x").start.empty());
  CHECK(parse_pomdp(head + "start: uniform\n" + tail, "x").start.empty());
  CHECK(parse_pomdp(head + "start: 2\n" + tail, "x").start == std::vector<double>{0, 0, 1});
  CHECK(parse_pomdp(head + "start: 0.5 0.25 0.25\n" + tail, "x").start == std::vector<double>{0.5, 0.25, 0.25});
  CHECK(parse_pomdp(head + "start exclude: 0\n" + tail, "x").start == std::vector<double>{0, 0.5, 0.5});
}

TEST_CASE("core: .pomdp write -> read is identical for the stop-uncontrolled model") {
  Pomdp m = make_stop_uncontrolled();
  const std::string text = pomdp_to_text(m);
  check_identical(parse_pomdp(text, "su.pomdp"), m);
  m.start.assign(192, 0.0);
  m.start[49] = 0.3;
  m.start[50] = 0.7;
  const Pomdp back = parse_pomdp(pomdp_to_text(m), "su.pomdp");
  check_identical(back, m);
  CHECK(pomdp_to_text(back) == pomdp_to_text(m));
}

TEST_CASE("core: .pomdp write -> read is identical for a Tiger built in code") {
  Pomdp m;
  m.state_names = {"tiger-left", "tiger-right"};
  m.action_names = {"listen", "open-left", "open-right"};
  m.observation_names = {"obs-left", "obs-right"};
  m.discount = 0.95;
  const auto un = SparseRows::from_dense({{0.5, 0.5}, {0.5, 0.5}});
  m.T = {SparseRows::from_dense({{1, 0}, {0, 1}}), un, un};
  m.Z = {SparseRows::from_dense({{0.85, 0.15}, {0.15, 0.85}}), un, un};
  m.R = {-1, -100, 10, -1, 10, -100};
  check_identical(parse_pomdp(pomdp_to_text(m), "t.pomdp"), m);
  m.state_names[0] = "tiger left";
  CHECK_THROWS_WITH_AS(pomdp_to_text(m), "cannot write states name 'tiger left' to a .pomdp file",
                       std::invalid_argument);
}

TEST_CASE("core: malformed .pomdp input names the file and line") {
  const std::string head = "discount: 0.9\nvalues: reward\nstates: 2\nactions: 1\nobservations: 2\n";  // lines 1-5
  const std::string okO = "O: * uniform\n";
  auto err = [&](const std::string& body) {
    try {
      parse_pomdp(head + body, "bad.pomdp");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(err("T: 0 : 0\n0.5\nT: 0 : 1 : 1 1\n" + okO) == "bad.pomdp:7: T: want 2 probabilities, got 1");
  CHECK(err("T: 0 : foo : 0 1\n") == "bad.pomdp:6: unknown state 'foo'");
  CHECK(err("T: 0 : 0 : 5 1\n") == "bad.pomdp:6: state index 5 out of range (2 states)");
  CHECK(err("T: 0 : 0 : 99999999999999999999999 1\n") ==
        "bad.pomdp:6: number '99999999999999999999999' is too large");
  CHECK(err("T: go : 0 : 0 1\n") == "bad.pomdp:6: unknown action 'go'");
  CHECK(err("start: 0.5 0.25 0.25\n") == "bad.pomdp:6: start: want 2 probabilities, got 3");
  CHECK(err("T: 0 : 0\n0.5 0.4\nT: 0 : 1 : 1 1\n" + okO) ==
        "bad.pomdp:6: T: action 0 (0), state 0 (0): row sums to 0.9 (want 1 within 1e-05)");
  CHECK(err("T: 0 : 0 : 0 1\n" + okO) == "bad.pomdp:8: T: action 0 (0), state 1 (1): row never given");
  CHECK(err("T: 0 identity\nO: 0 : 1\n0.5 0.6\nO: 0 : 0 : 0 1\n") ==
        "bad.pomdp:7: O: action 0 (0), state 1 (1): row sums to 1.1 (want 1 within 1e-05)");
  CHECK(err("T: 0 : 0 : 1 0.x\n") == "bad.pomdp:6: bad number '0.x'");
  CHECK(err("T: 0 : 0 : 1 1.5\n") == "bad.pomdp:6: probability 1.5 outside [0,1]");
  CHECK(err("T: 0 identity\n" + okO + "R: 0 : 0 : * : * ten\n") == "bad.pomdp:8: bad number 'ten'");
  CHECK(err("foo: 3\n") == "bad.pomdp:6: unknown keyword 'foo'");
  CHECK(err("T: 0 identity\n" + okO + "0.5\n") ==
        "bad.pomdp:8: O: want 4 probabilities, got 2");
  CHECK(err("T: 0 identity\n" + okO + "R: 0 : 0 : * : * 1\n0.5\n") ==
        "bad.pomdp:8: R: want one value after the entry, got 2");
  CHECK(err("0.5\n") == "bad.pomdp:6: observations: unexpected '0.5' after the count");
  CHECK(err("states: a 0.5\n") == "bad.pomdp:6: states declared twice");
  CHECK(err("T: 0 identity\n0.5\n") ==
        "bad.pomdp:7: T: want 4 probabilities, got 2");
  CHECK(err("states: 3\n") == "bad.pomdp:6: states declared twice");
  CHECK(err("") == "bad.pomdp:6: T: action 0 (0), state 0 (0): row never given");
  try {
    parse_pomdp("states: 2\nT: 0 identity\n", "early.pomdp");
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "early.pomdp:2: actions must be declared before this line");
  }
  try {
    parse_pomdp("discount: 1.5\n", "d.pomdp");
    FAIL("no error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()) == "d.pomdp:1: discount 1.5 outside [0,1]");
  }
  CHECK_THROWS_WITH_AS(read_pomdp_file("/nonexistent/x.pomdp"), "/nonexistent/x.pomdp: cannot open for reading",
                       std::runtime_error);
}

TEST_CASE("core: .alpha text has action index, values, blank line per vector") {
  QmdpPolicy p;
  p.alpha = {{189, 0.1}, {90, -1e-20}};
  CHECK(alpha_to_text(p) == "0\n189 0.10000000000000001\n\n1\n90 -9.9999999999999995e-21\n\n");
}
