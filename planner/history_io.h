// Reading and writing episode histories (planner/history.h) as compact text.
//
// Format (one file holds any number of episodes; '\n' line ends):
//   efsim-histories 1                      first line: magic + format version
//   episode ENV SEED STEPS                 one header per episode, e.g. "episode no-low-normal 17 3"
//   ACTION [RIVAL:OBS[:STATE] ...]         exactly STEPS step lines follow the header
// ACTION is stop|edge|go (the action applied AFTER this step's observations,
// a_t), RIVAL a non-negative rival id, OBS the observation index 0..191
// (StateTuple::index()), STATE (optional) the rival's DC's most likely state
// after the step's belief update, 0..191. A step where no rival was perceived is just the
// action. Blank lines and lines starting with '#' are ignored (comments).
// Example:
//   efsim-histories 1
//   # two rivals, rival 4 unseen at step 1
//   episode no-low-normal 17 3
//   stop 3:100 4:37
//   edge 3:101
//   go 3:102 4:38
//
// Directory layout: DIR/<env>.hist holds env's episodes; additional shards
// DIR/<env>.<anything>.hist (e.g. no-low-normal.part2.hist) are read too, in
// file-name order, so a generator may write one shard per batch and resume.
#pragma once
#include <filesystem>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "planner/history.h"

namespace efsim::planner {

// Writes all histories to `path` atomically (a temporary file in the same
// folder, then rename). Throws std::invalid_argument for an invalid record
// (observation outside 0..191, negative rival id, env with whitespace) and
// std::runtime_error for I/O failure.
void write_histories(const std::filesystem::path& path, std::span<const EpisodeHistory> histories);
void write_histories(std::ostream& out, std::span<const EpisodeHistory> histories);

// Throws std::runtime_error "FILE:LINE: message" for a malformed file: bad
// magic, bad header, bad action, bad rival:observation token, observation
// ≥ 192, a wrong step count (truncated episode / extra step lines).
std::vector<EpisodeHistory> read_histories(const std::filesystem::path& path);
std::vector<EpisodeHistory> read_histories(std::istream& in, const std::string& source_name);

// DIR/<env>.hist: where env's histories live (the generator writes here).
std::filesystem::path histories_path(const std::filesystem::path& dir, const std::string& env);
// With shards, DIR/<env>.<shard>.hist.
std::filesystem::path histories_path(const std::filesystem::path& dir, const std::string& env,
                                     const std::string& shard);
// Every DIR/<env>.hist and DIR/<env>.*.hist, in file-name order, concatenated.
// Throws std::runtime_error if there is none, or "FILE: episode N (seed S)
// is of environment 'x' in a file of 'y'" when an episode's env does not match.
std::vector<EpisodeHistory> read_histories_dir(const std::filesystem::path& dir,
                                               const std::string& env);

}  // namespace efsim::planner
