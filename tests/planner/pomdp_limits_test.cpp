// Issue 10: the .pomdp reader's size limits, sparse storage, the 1e-5 sum
// tolerance of the Cassandra reference parser, `reset`, and binary garbage in
// messages. Each bad input checks the exact "NAME:LINE: message".
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "planner/pomdp_file.h"
#include "planner/qmdp.h"

using namespace efsim::planner;

namespace {

std::string err(const std::string& text) {
  try {
    parse_pomdp(text, "big.pomdp");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

const std::string kHead = "discount: 0.9\nvalues: reward\n";  // lines 1-2

}  // namespace

TEST_CASE("pomdp limits: sizes beyond the documented limits are refused at their line") {
  CHECK(err(kHead + "states: 99999999\n") == "big.pomdp:3: states: 99999999 is more than the limit of 1000000");
  CHECK(err(kHead + "states: 2\nactions: 2\nobservations: 99999999\n") ==
        "big.pomdp:5: observations: 99999999 is more than the limit of 1000000");
  CHECK(err(kHead + "states: 1000000\nactions: 5\nobservations: 2\nT: * identity\n") ==
        "big.pomdp:6: 1000000 states x 5 actions = 5000000 rows, more than the limit of 4000000");
  // 100,000 states are allowed, but a dense 'uniform' over them is 10^10 probabilities.
  CHECK(err(kHead + "states: 100000\nactions: 1\nobservations: 2\nT: * uniform\n") ==
        "big.pomdp:6: T: this entry writes 100000 x 100000 probabilities, more than the limit of "
        "10000000 written per matrix family");
  CHECK(err(kHead + "states: 100000\nactions: 1\nobservations: 2\nT: * : * : * 0.5\n") ==
        "big.pomdp:6: T: this entry writes 100000 x 100000 probabilities, more than the limit of "
        "10000000 written per matrix family");
}

TEST_CASE("pomdp limits: 100,000 states with sparse rows load and solve") {
  const std::string text = kHead + "states: 100000\nactions: 1\nobservations: 2\nT: * identity\nO: * uniform\n"
                           "R: * : 5 : * : * 1\n";
  const Pomdp m = parse_pomdp(text, "big.pomdp");
  CHECK(m.num_states() == 100000);
  CHECK(m.T[0].entries.size() == 100000);
  CHECK(m.Z[0].entries.size() == 200000);
  CHECK(m.reward(5, 0) == 1);
  const QmdpPolicy p = solve_qmdp(m);
  CHECK(p.residual < 1e-4);
}

TEST_CASE("pomdp sparse storage: later writes override earlier ones, zeros included") {
  const std::string head = kHead + "states: 3\nactions: 1\nobservations: 1\nO: * uniform\n";  // lines 3-6
  // A single entry of 0 removes an earlier one; a row write drops everything before it.
  const Pomdp m = parse_pomdp(head + "T: 0 : 0 : 1 0.5\nT: 0 : 0 : 2 0.5\nT: 0 : 0 : 2 0\nT: 0 : 0 : 1 1\n"
                                     "T: 0 : 1 : 0 1\nT: 0 : 1\n0 0 1\nT: 0 : 2 : * 0.25\nT: 0 : 2 : 1 0.5\n",
                              "o.pomdp");
  CHECK(m.T[0].row(0).size() == 1);
  CHECK(m.T[0].at(0, 1) == 1);
  CHECK(m.T[0].row(1).size() == 1);
  CHECK(m.T[0].at(1, 2) == 1);
  CHECK(m.T[0].at(2, 0) == 0.25);
  CHECK(m.T[0].at(2, 1) == 0.5);
  CHECK(m.T[0].at(2, 2) == 0.25);
  // A later whole-matrix write replaces every row.
  const Pomdp n = parse_pomdp(head + "T: 0 : 0 : 1 1\nT: 0 identity\n", "o.pomdp");
  CHECK(n.T[0].at(0, 0) == 1);
  CHECK(n.T[0].at(0, 1) == 0);
}

TEST_CASE("pomdp rewards: the last matching entry wins per (s', o), without dense scratch") {
  const std::string head = kHead + "states: 2\nactions: 1\nobservations: 2\nT: 0 : 0\n0.5 0.5\nT: 0 : 1 : 1 1\n"
                           "O: * uniform\n";
  // R(0,0) = Σ T Σ Z R: entries (s'=1,*)=4 then (*,o=0)=2 then exact (1,1)=8 over a covering 1.
  const Pomdp m = parse_pomdp(head + "R: 0 : 0 : * : * 1\nR: 0 : 0 : 1 : * 4\nR: 0 : * : * : 0 2\n"
                                     "R: * : 0 : 1 : 1 8\n",
                              "r.pomdp");
  // s'=0: o0 -> 2, o1 -> 1; s'=1: o0 -> 2, o1 -> 8. Expected 0.5*(0.5*2+0.5*1) + 0.5*(0.5*2+0.5*8).
  CHECK(m.reward(0, 0) == doctest::Approx(0.5 * 1.5 + 0.5 * 5.0));
  CHECK(m.reward(1, 0) == doctest::Approx(1.0 * (0.5 * 2 + 0.5 * 0)));
}

TEST_CASE("pomdp tolerance: sums within 1e-5 are renormalized and reported, further off refused") {
  const std::string head = kHead + "states: 2\nactions: 1\nobservations: 2\n";  // lines 3-5
  // TagAvoid.pomdp (SARSOP's distribution) has a start that sums to 0.99999946.
  std::vector<std::string> notes;
  const Pomdp m = parse_pomdp(head + "start: 0.49999973 0.49999973\nT: 0 : 0\n0.4999999 0.4999999\n"
                                     "T: 0 : 1 : 1 1\nO: * uniform\n",
                              "tol.pomdp", &notes);
  CHECK(m.start[0] == doctest::Approx(0.5).epsilon(1e-15));
  CHECK(m.start[0] + m.start[1] == doctest::Approx(1.0).epsilon(1e-15));
  CHECK(m.T[0].at(0, 0) == doctest::Approx(0.5).epsilon(1e-15));
  REQUIRE(notes.size() == 2);
  CHECK(notes[0] == "tol.pomdp:7: T: action 0 (0), state 0 (0): row sums to 0.9999998; renormalized "
                    "(1 T rows in all)");
  CHECK(notes[1] == "tol.pomdp:6: start: sums to 0.99999946; renormalized");
  CHECK(err(head + "start: 0.4999 0.5\n") == "big.pomdp:6: start: sums to 0.9999 (want 1 within 1e-05)");
  CHECK(err(head + "T: 0 : 0\n0.49999 0.5\nT: 0 : 1 : 1 1\nO: * uniform\n") ==
        "big.pomdp:6: T: action 0 (0), state 0 (0): row sums to 0.99999 (want 1 within 1e-05)");
  CHECK(err(head + "T: 0 identity\nO: 0 : 0\n0.5 0.49998\nO: 0 : 1 : 1 1\n") ==
        "big.pomdp:7: O: action 0 (0), state 0 (0): row sums to 0.99998 (want 1 within 1e-05)");
}

TEST_CASE("pomdp reset and garbage: said plainly") {
  const std::string head = kHead + "states: 2\nactions: 1\nobservations: 2\n";
  CHECK(err(head + "T: 0 : 0 reset\n") ==
        "big.pomdp:6: T: 'reset' (return to the start belief) is not supported");
  CHECK(err(head + "T: 0 reset\n") == "big.pomdp:6: T: 'reset' (return to the start belief) is not supported");
  CHECK(err(head + "\x01\xff\xfe\x7f: 1\n") == "big.pomdp:6: unknown keyword '\\x01\\xFF\\xFE\\x7F'");
  CHECK(err(head + "T: 0 : 0 : 1 " + std::string(100, 'z') + "\n") ==
        "big.pomdp:6: bad number '" + std::string(40, 'z') + "...'");
}
