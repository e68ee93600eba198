// efsim explain on a hand-written 3-step trace (exact expected text), the
// trace reader's FILE:LINE errors, and nearest-step selection.
#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

#include "tools/debug/explain.h"
#include "tools/debug/trace.h"

using namespace efsim::debug;

namespace {
// Step 124: stop-sign rule (driving to the line), one new DC (rival 3).
// Step 125: released; rival 3's belief moves to at; new DC 5 sees a blocker
//           and wants stop (10.5 vs 4.0): it decides. DC 7 dropped.
// Step 126: both DCs dropped: no DC -> go.
const std::string kTrace =
    R"({"t":6.2,"step":124,"ego":{"x":1,"y":2,"yaw":0,"speed":2,"position":"before","applied":"go","planned":"go","decided_by":"stop-sign rule"},"visibility":0.4,"released":false,"dcs":[{"rival":3,"perceived":true,"created":true,"observation":{"rival_pos":"before","rival_blocking":"no"},"belief":{"marginals":{"rival_pos":{"before":0.7,"at":0.3},"rival_blocking":{"yes":0.1,"no":0.9}},"top":[{"state":"before-no","index":2,"p":0.63}]},"values":{"stop":1,"edge":2,"go":3},"wanted":"go","fallback":false}],"dropped":[]}
{"t":6.25,"step":125,"ego":{"x":1,"y":2.1,"yaw":0,"speed":1.5,"position":"at","applied":"stop","planned":"stop","decided_by":{"dc":5}},"visibility":0.5,"released":true,"dcs":[{"rival":3,"perceived":true,"created":false,"observation":{"rival_pos":"at","rival_blocking":"no"},"belief":{"marginals":{"rival_pos":{"before":0.4,"at":0.6},"rival_blocking":{"yes":0.2,"no":0.8}},"top":[{"state":"at-no","index":3,"p":0.48}]},"values":{"stop":2,"edge":2.5,"go":3},"wanted":"go","fallback":false},{"rival":5,"perceived":true,"created":true,"observation":{"rival_pos":"at","rival_blocking":"yes"},"belief":{"marginals":{"rival_pos":{"before":0.25,"at":0.75},"rival_blocking":{"yes":0.9,"no":0.1}},"top":[{"state":"at-yes","index":1,"p":0.675}]},"values":{"stop":10.5,"edge":4,"go":-20},"wanted":"stop","fallback":false}],"dropped":[7]}

{"t":6.3,"step":126,"ego":{"x":1,"y":2.2,"yaw":0,"speed":1.2,"position":"at","applied":"go","planned":"go","decided_by":"no DC -> go"},"visibility":0.6,"released":true,"dcs":[],"dropped":[3,5]}
)";
}  // namespace

TEST_CASE("debug: explain a DC decision, with what changed") {
  const auto steps = parse_trace(kTrace, "hand.jsonl");
  REQUIRE(steps.size() == 3);
  CHECK(explain_at(steps, 6.26) ==
        "t = 6.25 s (step 125): the ego applied stop (ego_pos at, speed 1.50 m/s after the step, visibility 0.50)\n"
        "decided by: the DC of rival 5 (the safest wish of 2 DCs)\n"
        "DC of rival 5: perceived, new this step (uniform belief + first observation)\n"
        "  observation: rival_pos=at rival_blocking=yes\n"
        "  believes: rival_pos=at 0.75, rival_blocking=yes 0.90\n"
        "  values: stop 10.50, edge 4.00, go -20.00 -> wants stop, by 6.50 over edge\n"
        "other DCs: rival 3 wants go\n"
        "since t = 6.20 s: applied go -> stop; stop sign released; new DC 5; dropped DC 7; "
        "rival 3 rival_pos=at 0.30 -> 0.60\n");
}

TEST_CASE("debug: explain the stop-sign rule, outside the episode") {
  const auto steps = parse_trace(kTrace, "hand.jsonl");
  CHECK(explain_at(steps, 0.0) ==
        "note: t = 0.00 s is outside the episode (6.20 .. 6.30 s); showing the nearest step\n"
        "t = 6.20 s (step 124): the ego applied go (ego_pos before, speed 2.00 m/s after the step, visibility 0.40)\n"
        "decided by: the stop-sign rule (not released yet: drive to the line, stand still there for the hold time); "
        "the DCs planned go (DC of rival 3)\n"
        "DC of rival 3 (planned): perceived, new this step (uniform belief + first observation)\n"
        "  observation: rival_pos=before rival_blocking=no\n"
        "  believes: rival_pos=before 0.70, rival_blocking=no 0.90\n"
        "  values: stop 1.00, edge 2.00, go 3.00 -> wants go, by 1.00 over edge\n"
        "other DCs: none\n"
        "since: first step of the episode\n");
}

TEST_CASE("debug: explain no DC -> go") {
  const auto steps = parse_trace(kTrace, "hand.jsonl");
  CHECK(explain_at(steps, 6.3) ==
        "t = 6.30 s (step 126): the ego applied go (ego_pos at, speed 1.20 m/s after the step, visibility 0.60)\n"
        "decided by: no DC -> go (no rival perceived or remembered, or the always-go policy)\n"
        "other DCs: none\n"
        "since t = 6.25 s: applied stop -> go; dropped DC 3; dropped DC 5\n");
}

TEST_CASE("debug: follow one rival's DC as a table") {
  const auto steps = parse_trace(kTrace, "hand.jsonl");
  const std::string table = explain_rival(steps, 5, "hand.jsonl");
  CHECK(table ==
        "rival 5: a DC at 1 of 3 steps, t = 6.25 .. 6.25 s ('*': this DC decided)\n"
        "      t seen  observation                      rival_pos    blocking   los             stop      edge        go  "
        "wanted applied\n"
        "   6.25  yes  at-yes                           at 0.75      yes 0.90   ?              10.50      4.00    -20.00  "
        "stop   stop *\n");
  const std::string t3 = explain_rival(steps, 3, "hand.jsonl");
  CHECK(t3.find("   6.20  yes  before-no                        before 0.70  no 0.90") != std::string::npos);
  CHECK(t3.find("go     stop\n") != std::string::npos);  // rival 3 wanted go while rival 5 stopped the ego
  CHECK_THROWS_WITH_AS(explain_rival(steps, 42, "hand.jsonl"),
                       "rival 42: no DC in hand.jsonl (rivals with a DC: 3, 5)", std::runtime_error);
}

TEST_CASE("debug: explain a step where nothing changed says since when") {
  auto steps = parse_trace(kTrace, "hand.jsonl");
  steps.push_back(steps.back());
  steps.back().t = 6.35;
  steps.back().step = 127;
  steps.back().dropped.clear();
  const std::string text = explain_at(steps, 6.35);
  CHECK(text.substr(text.find("since")) == "since t = 6.30 s: no change (go since t = 6.30 s)\n");
}

TEST_CASE("debug: nearest step, ties to the earlier") {
  const auto steps = parse_trace(kTrace, "hand.jsonl");
  CHECK(nearest_step(steps, 6.21) == 0);
  CHECK(nearest_step(steps, 6.24) == 1);
  CHECK(nearest_step(steps, 100) == 2);
  CHECK(nearest_step(steps, -5) == 0);
}

TEST_CASE("debug: malformed trace lines name the file and line") {
  const std::string good = kTrace.substr(0, kTrace.find('\n') + 1);
  CHECK_THROWS_WITH_AS(parse_trace(good + "{\"t\": 7,\n", "x.jsonl"), doctest::Contains("x.jsonl:2: malformed JSON"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_trace("[1,2]\n", "x.jsonl"), "x.jsonl:1: a trace line must be a JSON object",
                       std::runtime_error);
  std::string no_applied = good;
  no_applied.replace(no_applied.find("\"applied\":\"go\","), 15, "");
  CHECK_THROWS_WITH_AS(parse_trace(no_applied, "x.jsonl"), "x.jsonl:1: missing field 'ego.applied'",
                       std::runtime_error);
  std::string bad_action = good;
  bad_action.replace(bad_action.find("\"wanted\":\"go\""), 13, "\"wanted\":\"fly\"");
  CHECK_THROWS_WITH_AS(parse_trace(bad_action, "x.jsonl"),
                       "x.jsonl:1: field 'dcs[0].wanted': unknown action 'fly' (want stop, edge or go)",
                       std::runtime_error);
  std::string bad_number = good;
  bad_number.replace(bad_number.find("\"speed\":2"), 9, "\"speed\":\"2\"");
  CHECK_THROWS_WITH_AS(parse_trace(bad_number, "x.jsonl"), "x.jsonl:1: field 'ego.speed' is not a number",
                       std::runtime_error);
  std::string ghost = good;
  ghost.replace(ghost.find("\"stop-sign rule\""), 16, "{\"dc\":9}");
  CHECK_THROWS_WITH_AS(parse_trace(ghost, "x.jsonl"), "x.jsonl:1: decided_by names rival 9, which has no DC here",
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_trace(good + good, "x.jsonl"), doctest::Contains("x.jsonl:2: time 6.2"),
                       std::runtime_error);
  CHECK_THROWS_WITH_AS(parse_trace("\n\n", "x.jsonl"), "x.jsonl: empty trace (no step)", std::runtime_error);
  CHECK_THROWS_WITH_AS(read_trace("/nonexistent/t.jsonl"), "/nonexistent/t.jsonl: cannot open trace",
                       std::runtime_error);
}
