// Text I/O of episode histories (format documented in history_io.h).
#include "planner/atomic_file.h"
#include "planner/history_io.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "planner/stop_uncontrolled.h"

namespace efsim::planner {
namespace {

constexpr const char* kMagic = "efsim-histories 1";

std::vector<std::string> split_ws(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string tok;
  while (in >> tok) out.push_back(tok);
  return out;
}

template <class T>
bool parse_number(const std::string& s, T& value) {
  const auto* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, value);
  return r.ec == std::errc{} && r.ptr == end;
}

}  // namespace

void write_histories(std::ostream& out, std::span<const EpisodeHistory> histories) {
  out << kMagic << '\n';
  for (const auto& h : histories) {
    if (h.env.empty() || std::any_of(h.env.begin(), h.env.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
      throw std::invalid_argument("history env '" + h.env + "': must be non-empty without whitespace");
    out << "episode " << h.env << ' ' << h.seed << ' ' << h.steps.size() << '\n';
    for (const auto& step : h.steps) {
      const int a = static_cast<int>(step.applied);
      if (a < 0 || a >= kNumActions)
        throw std::invalid_argument("history step applied: action " + std::to_string(a) + " out of range");
      out << action_name(step.applied);
      for (const auto& ro : step.observations) {
        if (ro.rival_id < 0)
          throw std::invalid_argument("history rival_id " + std::to_string(ro.rival_id) + ": must be >= 0");
        if (ro.observation < 0 || ro.observation >= kNumStates)
          throw std::invalid_argument("history observation " + std::to_string(ro.observation) +
                                      ": out of range 0..191");
        if (ro.state >= kNumStates)
          throw std::invalid_argument("history state " + std::to_string(ro.state) + ": out of range 0..191");
        if (&ro != &step.observations.front() &&
            std::any_of(step.observations.data(), &ro, [&](const RivalObservation& o) { return o.rival_id == ro.rival_id; }))
          throw std::invalid_argument("history rival_id " + std::to_string(ro.rival_id) + ": twice in one step");
        out << ' ' << ro.rival_id << ':' << ro.observation;
        if (ro.state >= 0) out << ':' << ro.state;  // the DC's most likely state, when recorded
      }
      out << '\n';
    }
  }
}

void write_histories(const std::filesystem::path& path, std::span<const EpisodeHistory> histories) {
  std::ostringstream text;
  write_histories(text, histories);  // validate everything before touching the disk
  write_file_atomic(path, text.str());
}

std::vector<EpisodeHistory> read_histories(std::istream& in, const std::string& name) {
  std::vector<EpisodeHistory> out;
  std::string line;
  int lineno = 0;
  auto fail = [&](const std::string& msg) -> void {
    throw std::runtime_error(name + ":" + std::to_string(lineno) + ": " + msg);
  };
  bool magic = false;
  std::size_t expected = 0;   // step lines still owed by the current episode
  int header_line = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto toks = split_ws(line);
    if (toks.empty() || toks[0][0] == '#') continue;
    if (!magic) {
      if (line != kMagic) fail("not a history file: want first line '" + std::string(kMagic) + "'");
      magic = true;
      continue;
    }
    if (toks[0] == "episode") {
      if (expected != 0)
        fail("episode header, but the episode at line " + std::to_string(header_line) + " still lacks " +
             std::to_string(expected) + " step line(s)");
      if (toks.size() != 4) fail("want 'episode ENV SEED STEPS'");
      EpisodeHistory h;
      h.env = toks[1];
      if (!parse_number(toks[2], h.seed)) fail("bad seed '" + toks[2] + "'");
      if (!parse_number(toks[3], expected)) fail("bad step count '" + toks[3] + "'");
      header_line = lineno;
      out.push_back(std::move(h));
      continue;
    }
    if (out.empty() || expected == 0)
      fail("step line outside an episode (more step lines than the header's count?)");
    HistoryStep step;
    try {
      step.applied = parse_action(toks[0]);
    } catch (const std::exception&) {
      fail("bad action '" + toks[0] + "': want stop|edge|go");
    }
    for (std::size_t i = 1; i < toks.size(); ++i) {
      const auto& tok = toks[i];
      const auto colon = tok.find(':');
      // RIVAL:OBS, or RIVAL:OBS:STATE with the DC's most likely state (the message keeps
      // the basic form, which old files use).
      const auto colon2 = colon == std::string::npos ? std::string::npos : tok.find(':', colon + 1);
      RivalObservation ro;
      if (colon == std::string::npos || !parse_number(tok.substr(0, colon), ro.rival_id) ||
          !parse_number(tok.substr(colon + 1, colon2 == std::string::npos ? std::string::npos : colon2 - colon - 1),
                        ro.observation) ||
          ro.rival_id < 0 || (colon2 != std::string::npos && !parse_number(tok.substr(colon2 + 1), ro.state)))
        fail("bad rival observation '" + tok + "': want RIVAL:OBS or RIVAL:OBS:STATE");
      if (colon2 != std::string::npos && (ro.state < 0 || ro.state >= kNumStates))
        fail("state " + std::to_string(ro.state) + " out of range 0..191 in '" + tok + "'");
      if (ro.observation < 0 || ro.observation >= kNumStates)
        fail("observation " + std::to_string(ro.observation) + " out of range 0..191 in '" + tok + "'");
      // The same rival twice in one step would be counted twice.
      for (std::size_t j = 0; j + 1 < i; ++j)
        if (step.observations[j].rival_id == ro.rival_id)
          fail("rival " + std::to_string(ro.rival_id) + " appears twice in one step ('" + toks[j + 1] + "' and '" +
               tok + "')");
      step.observations.push_back(ro);
    }
    out.back().steps.push_back(std::move(step));
    --expected;
  }
  if (!magic) {
    lineno = std::max(lineno, 1);
    fail("empty file: want first line '" + std::string(kMagic) + "'");
  }
  if (expected != 0) {
    ++lineno;
    fail("truncated: the episode at line " + std::to_string(header_line) + " lacks " +
         std::to_string(expected) + " step line(s)");
  }
  return out;
}

std::vector<EpisodeHistory> read_histories(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  return read_histories(in, path.string());
}

std::filesystem::path histories_path(const std::filesystem::path& dir, const std::string& env) {
  return dir / (env + ".hist");
}

std::filesystem::path histories_path(const std::filesystem::path& dir, const std::string& env,
                                     const std::string& shard) {
  return dir / (env + "." + shard + ".hist");
}

std::vector<EpisodeHistory> read_histories_dir(const std::filesystem::path& dir, const std::string& env) {
  if (!std::filesystem::is_directory(dir))
    throw std::runtime_error(dir.string() + ": not a directory");
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const auto fname = e.path().filename().string();
    if (fname.size() < 5 || fname.substr(fname.size() - 5) != ".hist") continue;
    if (fname == env + ".hist" || fname.rfind(env + ".", 0) == 0) files.push_back(e.path());
  }
  if (files.empty())
    throw std::runtime_error(dir.string() + ": no histories of environment '" + env + "' (want " +
                             histories_path(dir, env).string() + " or " + env + ".*.hist)");
  std::sort(files.begin(), files.end());
  std::vector<EpisodeHistory> out;
  for (const auto& f : files) {
    // Re-scan for the header line of a mismatching episode to name it.
    auto part = read_histories(f);
    for (std::size_t i = 0; i < part.size(); ++i)
      if (part[i].env != env)
        throw std::runtime_error(f.string() + ": episode " + std::to_string(i + 1) + " (seed " +
                                 std::to_string(part[i].seed) + ") is of environment '" + part[i].env +
                                 "' in a file of '" + env + "'");
    for (auto& h : part) out.push_back(std::move(h));
  }
  return out;
}

}  // namespace efsim::planner
