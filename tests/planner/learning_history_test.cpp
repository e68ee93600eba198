// History text format: round trip, malformed files with line numbers, directory layout.
#include <doctest/doctest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "planner/history_io.h"
#include "tests/cli/cli_runner.h"

using namespace efsim::planner;
using efsim::test::TempDir;
using efsim::test::read_text;
using efsim::test::write_text;

namespace {

EpisodeHistory make_episode(const std::string& env, std::uint64_t seed) {
  EpisodeHistory h;
  h.env = env;
  h.seed = seed;
  h.steps = {{Action::stop, {{3, 100}, {4, 37}}}, {Action::edge, {{3, 101}}}, {Action::go, {}},
             {Action::go, {{3, 191}, {4, 0}}}};
  return h;
}

std::string read_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_histories(in, "h.hist");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("learning: histories write the documented text and read back equal") {
  TempDir dir;
  const std::vector<EpisodeHistory> hs{make_episode("no-low-normal", 17), make_episode("no-low-normal", 18)};
  const auto path = histories_path(dir.path, "no-low-normal");
  CHECK(path == dir.path / "no-low-normal.hist");
  write_histories(path, hs);
  CHECK(!std::filesystem::exists(dir / "no-low-normal.hist.tmp"));
  const std::string text = read_text(path);
  CHECK(text.rfind(
            "efsim-histories 1\nepisode no-low-normal 17 4\nstop 3:100 4:37\nedge 3:101\ngo\ngo 3:191 4:0\n"
            "episode no-low-normal 18 4\n",
            0) == 0);
  const auto back = read_histories(path);
  REQUIRE(back.size() == 2);
  CHECK(back[1].seed == 18);
  CHECK(back[0].env == "no-low-normal");
  REQUIRE(back[0].steps.size() == 4);
  CHECK(back[0].steps[1].applied == Action::edge);
  REQUIRE(back[0].steps[0].observations.size() == 2);
  CHECK(back[0].steps[0].observations[1].rival_id == 4);
  CHECK(back[0].steps[0].observations[1].observation == 37);
  CHECK(back[0].steps[2].observations.empty());
  CHECK(back[0].steps[3].observations[0].observation == 191);
}

TEST_CASE("learning: malformed history files name the file and line") {
  const std::string head = "efsim-histories 1\nepisode no-low-normal 1 2\n";
  CHECK(read_error("hello\n") == "h.hist:1: not a history file: want first line 'efsim-histories 1'");
  CHECK(read_error("") == "h.hist:1: empty file: want first line 'efsim-histories 1'");
  CHECK(read_error(head + "stop 1:5\nfly 1:6\n") == "h.hist:4: bad action 'fly': want stop|edge|go");
  CHECK(read_error(head + "stop 1:192\ngo\n") == "h.hist:3: observation 192 out of range 0..191 in '1:192'");
  CHECK(read_error(head + "stop 1-5\ngo\n") == "h.hist:3: bad rival observation '1-5': want RIVAL:OBS or RIVAL:OBS:STATE");
  CHECK(read_error(head + "stop -1:5\ngo\n") == "h.hist:3: bad rival observation '-1:5': want RIVAL:OBS or RIVAL:OBS:STATE");
  CHECK(read_error("efsim-histories 1\nepisode no-low-normal 1 x\n") == "h.hist:2: bad step count 'x'");
  CHECK(read_error("efsim-histories 1\nepisode no-low-normal\n") == "h.hist:2: want 'episode ENV SEED STEPS'");
  CHECK(read_error(head + "stop 1:5\n") == "h.hist:4: truncated: the episode at line 2 lacks 1 step line(s)");
  CHECK(read_error(head + "stop\ngo\ngo\n") ==
        "h.hist:5: step line outside an episode (more step lines than the header's count?)");
  CHECK(read_error(head + "stop\nepisode no-low-normal 2 1\ngo\n") ==
        "h.hist:4: episode header, but the episode at line 2 still lacks 1 step line(s)");
  // Comments and blank lines are fine anywhere.
  std::istringstream ok("# made by hand\nefsim-histories 1\n\nepisode no-low-normal 1 1\n# step\ngo 2:3\n");
  CHECK(read_histories(ok, "ok").at(0).steps.at(0).observations.at(0).observation == 3);
}

TEST_CASE("learning: writing an invalid history throws and leaves no file") {
  TempDir dir;
  auto h = make_episode("no-low-normal", 1);
  h.steps[0].observations[0].observation = 192;
  const std::vector<EpisodeHistory> hs{h};
  CHECK_THROWS_WITH_AS(write_histories(dir / "x.hist", hs), "history observation 192: out of range 0..191",
                       std::invalid_argument);
  CHECK(!std::filesystem::exists(dir / "x.hist"));
  CHECK(!std::filesystem::exists(dir / "x.hist.tmp"));
}

TEST_CASE("learning: read_histories_dir reads ENV.hist and ENV.*.hist shards in name order") {
  TempDir dir;
  const std::vector<EpisodeHistory> a{make_episode("no-low-normal", 1)};
  const std::vector<EpisodeHistory> b{make_episode("no-low-normal", 2), make_episode("no-low-normal", 3)};
  const std::vector<EpisodeHistory> other{make_episode("yes-low-normal", 9)};
  write_histories(histories_path(dir.path, "no-low-normal"), a);
  write_histories(histories_path(dir.path, "no-low-normal", "b"), b);
  write_histories(histories_path(dir.path, "yes-low-normal"), other);
  const auto all = read_histories_dir(dir.path, "no-low-normal");
  REQUIRE(all.size() == 3);
  // "no-low-normal.b.hist" sorts before "no-low-normal.hist".
  CHECK(all[0].seed == 2);
  CHECK(all[1].seed == 3);
  CHECK(all[2].seed == 1);
  CHECK(read_histories_dir(dir.path, "yes-low-normal").size() == 1);
  CHECK_THROWS_WITH_AS(read_histories_dir(dir.path, "yes-high-normal"),
                       doctest::Contains("no histories of environment 'yes-high-normal'"), std::runtime_error);
  const std::vector<EpisodeHistory> wrong{make_episode("yes-low-normal", 5)};
  write_histories(histories_path(dir.path, "no-low-normal", "c"), wrong);
  CHECK_THROWS_WITH_AS(read_histories_dir(dir.path, "no-low-normal"),
                       doctest::Contains("episode 1 (seed 5) is of environment 'yes-low-normal' in a file of "
                                         "'no-low-normal'"),
                       std::runtime_error);
}
