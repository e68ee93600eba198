#include "tools/experiment/config.h"

#include <tinyxml2.h>

#include "agents/scenario.h"
#include "worlds/world_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace efsim::experiment {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\n\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\n\r") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(trim(item));
  return out;
}

bool parse_u64(const std::string& s, std::uint64_t& v) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Reads one element's attributes against the set it may have, so an unknown
// attribute (a typo) is an error instead of a silently ignored setting.
class Element {
 public:
  Element(const tinyxml2::XMLElement* e, std::string file, std::set<std::string> allowed)
      : e_(e), file_(std::move(file)) {
    for (auto* a = e->FirstAttribute(); a; a = a->Next())
      if (!allowed.count(a->Name())) fail(std::string("unknown attribute '") + a->Name() + "'");
  }
  [[noreturn]] void fail(const std::string& msg) const {
    throw std::runtime_error(file_ + ":" + std::to_string(e_->GetLineNum()) + ": <" + e_->Name() +
                             ">: " + msg);
  }
  const char* raw(const char* name) const { return e_->Attribute(name); }
  double number(const char* name, double def, double lo, double hi) const {
    const char* v = raw(name);
    if (!v) return def;
    double x = 0;
    const std::string s = trim(v);
    const auto r = std::from_chars(s.data(), s.data() + s.size(), x);
    if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(x))
      fail(std::string("attribute '") + name + "': not a number: '" + v + "'");
    if (x < lo || x > hi)
      fail(std::string("attribute '") + name + "': " + s + " is out of range [" + fmt(lo) + ", " +
           fmt(hi) + "]");
    return x;
  }
  int integer(const char* name, int def, int lo, int hi) const {
    const double x = number(name, def, lo, hi);
    if (x != std::floor(x)) fail(std::string("attribute '") + name + "': not an integer");
    return static_cast<int>(x);
  }
  std::string text(const char* name, const std::string& def) const {
    const char* v = raw(name);
    return v ? trim(v) : def;
  }
  std::vector<planner::Environment> envs(const char* name, std::vector<planner::Environment> def,
                                         const planner::EnvironmentSpace& space, const std::string& world) const {
    const char* v = raw(name);
    if (!v) return def;
    if (trim(v) == "all") return space.all();
    std::vector<planner::Environment> out;
    for (const auto& part : split(v, ',')) {
      planner::Environment env;
      try {
        env = space.parse(part);
      } catch (const std::exception& e) {
        fail(std::string("attribute '") + name + "': " + e.what() + (world.empty() ? "" : " in world " + world));
      }
      // A repeat would be trained/evaluated twice and could be picked twice as a source.
      if (std::find(out.begin(), out.end(), env) != out.end())
        fail(std::string("attribute '") + name + "': '" + part + "' given twice");
      out.push_back(env);
    }
    if (out.empty()) fail(std::string("attribute '") + name + "': empty list");
    return out;
  }
  std::vector<std::uint64_t> seeds(const char* name, std::vector<std::uint64_t> def) const {
    const char* v = raw(name);
    if (!v) return def;
    try {
      return parse_seed_list(v);
    } catch (const std::exception& e) {
      fail(std::string("attribute '") + name + "': " + e.what());
    }
  }

 private:
  static std::string fmt(double x) {
    std::ostringstream o;
    o << x;
    return o.str();
  }
  const tinyxml2::XMLElement* e_;
  std::string file_;
};

std::vector<std::uint64_t> range(std::uint64_t a, std::uint64_t b) {
  std::vector<std::uint64_t> v;
  for (auto i = a; i <= b; ++i) v.push_back(i);
  return v;
}

}  // namespace

std::vector<std::uint64_t> parse_seed_list(const std::string& text) {
  const auto bad = [&] { return std::invalid_argument("bad seed range '" + text + "': want A..B or A,B,C"); };
  constexpr std::uint64_t kMaxSeeds = 10'000'000;
  std::vector<std::uint64_t> out;
  if (trim(text).empty()) throw bad();
  for (const auto& part : split(text, ',')) {
    const auto dots = part.find("..");
    std::uint64_t a = 0, b = 0;
    if (dots == std::string::npos) {
      if (!parse_u64(part, a)) throw bad();
      out.push_back(a);
    } else {
      if (!parse_u64(trim(part.substr(0, dots)), a) || !parse_u64(trim(part.substr(dots + 2)), b) || b < a)
        throw bad();
      if (b - a >= kMaxSeeds || out.size() + (b - a) >= kMaxSeeds)
        throw std::invalid_argument("bad seed range '" + text + "': more than the limit of " +
                                    std::to_string(kMaxSeeds) + " seeds");
      for (auto i = a;; ++i) {  // not `i <= b`: that never ends for b = UINT64_MAX
        out.push_back(i);
        if (i == b) break;
      }
    }
  }
  // A repeated seed would run the same episode twice and count it twice.
  std::vector<std::uint64_t> sorted = out;
  std::sort(sorted.begin(), sorted.end());
  const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
  if (dup != sorted.end()) {
    const auto first = std::find(out.begin(), out.end(), *dup);
    const auto second = std::find(first + 1, out.end(), *dup);
    throw std::invalid_argument("bad seed range '" + text + "': seed " + std::to_string(*dup) +
                                " is listed twice (items " + std::to_string(first - out.begin() + 1) + " and " +
                                std::to_string(second - out.begin() + 1) + ")");
  }
  return out;
}

void check_holdouts(const ExperimentConfig& c, const std::string& holdout_where, const std::string& efforts_where) {
  for (const auto& h : c.holdouts) {
    if (std::find(c.training_envs.begin(), c.training_envs.end(), h) == c.training_envs.end())
      throw std::runtime_error(holdout_where + ": " + planner::environment_name(h) +
                               " is not among the training environments of " + c.training_at);
    const auto sources = static_cast<int>(c.training_envs.size()) - 1;
    for (int effort : c.efforts)
      if (effort > sources)
        throw std::runtime_error(efforts_where + ": effort " + std::to_string(effort) + " needs " +
                                 std::to_string(effort) + " training environments besides the holdout " +
                                 planner::environment_name(h) + ", but " + c.training_at + " gives " +
                                 std::to_string(sources));
  }
}

void check_world_file(const ExperimentConfig& c) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(c.world_file, ec))
    throw std::runtime_error(c.world_origin + ": no file '" + c.world_file.string() + "'" +
                             (c.world_relative ? " (a relative path is relative to the config file)" : ""));
}

namespace {
// `world` names the world file in messages ("" when the space was given).
ExperimentConfig parse_with(const std::string& text, const std::filesystem::path& path,
                            const planner::EnvironmentSpace& environments, const std::string& world);
}  // namespace

ExperimentConfig load_experiment_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open the experiment config");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_experiment_config(ss.str(), path);
}

ExperimentConfig parse_experiment_config(const std::string& text, const std::filesystem::path& path) {
  // A first look for <world file>: its <environments> are the names the rest
  // of the config may use. Everything else is checked by the full parse.
  const std::string file = path.string();
  tinyxml2::XMLDocument doc;
  // Malformed XML or a wrong root: the full parse reports it (no environment is read).
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS || !doc.RootElement() ||
      std::string(doc.RootElement()->Name()) != "experiment")
    return parse_with(text, path, planner::EnvironmentSpace::paper(), "");
  const auto* root = doc.RootElement();
  const tinyxml2::XMLElement* e = root->FirstChildElement("world");
  if (!e)
    throw std::runtime_error(file + ":" + std::to_string(root->GetLineNum()) +
                             ": <experiment> needs a <world file=\"...\"/>");
  const char* w = e->Attribute("file");
  if (!w || trim(w).empty())
    throw std::runtime_error(file + ":" + std::to_string(e->GetLineNum()) + ": <world>: attribute 'file' is required");
  ExperimentConfig where;
  where.world_file = path.parent_path() / trim(w);
  where.world_origin = file + ":" + std::to_string(e->GetLineNum()) + ": <world>: attribute 'file'";
  where.world_relative = std::filesystem::path(trim(w)).is_relative();
  check_world_file(where);
  const agents::Scenario world = worlds::load_world(where.world_file.string());
  planner::EnvironmentSpace space;
  try {
    space = agents::environment_space(world);
  } catch (const std::invalid_argument& ex) {
    throw std::runtime_error(where.world_file.string() + ": <environments>: " + ex.what());
  }
  return parse_with(text, path, space, where.world_file.string());
}

ExperimentConfig parse_experiment_config(const std::string& text, const std::filesystem::path& path,
                                         const planner::EnvironmentSpace& environments) {
  return parse_with(text, path, environments, "");
}

namespace {

ExperimentConfig parse_with(const std::string& text, const std::filesystem::path& path,
                            const planner::EnvironmentSpace& environments, const std::string& world) {
  const std::string file = path.string();
  ExperimentConfig c;
  c.environments = environments;
  c.text = text;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(c.text.data(), c.text.size()) != tinyxml2::XML_SUCCESS)
    throw std::runtime_error(file + ":" + std::to_string(doc.ErrorLineNum()) + ": malformed XML (" + doc.ErrorName() + ")");
  const auto* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "experiment")
    throw std::runtime_error(file + ":" + std::to_string(root ? root->GetLineNum() : 1) +
                             ": the root element must be <experiment>");
  const Element root_attributes(root, file, {"name"});  // validates them
  (void)root_attributes;
  c.training_envs = environments.all();
  c.training_seeds = range(0, 100);
  // The paper's holdout; a world without it must name its own (checked below).
  try {
    c.holdouts = {environments.parse("no-low-normal")};
  } catch (const std::invalid_argument&) {
    c.holdouts.clear();
  }
  bool have_world = false, holdout_all = false;
  int training_line = 0, efforts_line = 0, holdout_line = 0;
  std::set<std::string> seen;
  for (auto* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string name = e->Name();
    if (seen.count(name))
      throw std::runtime_error(file + ":" + std::to_string(e->GetLineNum()) + ": <" + name +
                               "> given twice");
    seen.insert(name);
    if (name == "world") {
      Element el(e, file, {"file", "decision_period_s"});
      const std::string w = el.text("file", "");
      if (w.empty()) el.fail("attribute 'file' is required");
      if (el.raw("decision_period_s")) {
        c.decision_period_s = el.number("decision_period_s", 0, 0, 60);
      }
      c.world_file = path.parent_path() / w;
      c.world_origin = file + ":" + std::to_string(e->GetLineNum()) + ": <world>: attribute 'file'";
      c.world_relative = std::filesystem::path(w).is_relative();
      have_world = true;
    } else if (name == "training") {
      Element el(e, file, {"environments", "seeds", "prior_count", "count", "exploration", "prior_step_s"});
      const std::string count = el.text("count", planner::count_source_name(c.count));
      if (count != "observation" && count != "belief")
        el.fail("attribute 'count': '" + count + "': want observation or belief");
      c.count = planner::parse_count_source(count);
      c.exploration = el.number("exploration", c.exploration, 0, 1);
      c.prior_step_s = el.number("prior_step_s", c.prior_step_s, 0, 60);
      training_line = e->GetLineNum();
      c.training_envs = el.envs("environments", c.training_envs, environments, world);
      c.training_seeds = el.seeds("seeds", c.training_seeds);
      c.prior_count = el.number("prior_count", c.prior_count, 0, 1e12);
      // 0 passes the range but the posterior mean needs > 0 (it would fail only after training).
      if (!(c.prior_count > 0)) el.fail("attribute 'prior_count': must be > 0");
    } else if (name == "evaluation") {
      Element el(e, file, {"holdout", "efforts", "trials", "first_seed"});
      if (el.raw("holdout")) holdout_line = e->GetLineNum();
      // "all": every training environment in turn (resolved below, as
      // <training> may come later in the file).
      holdout_all = el.text("holdout", "") == "all";
      if (!holdout_all) c.holdouts = el.envs("holdout", c.holdouts, environments, world);
      if (const char* v = el.raw("efforts")) {
        efforts_line = e->GetLineNum();
        c.efforts.clear();
        // At most every environment of the world but the holdout (the paper: 17).
        const std::string most = std::to_string(std::max<std::size_t>(environments.size(), 2) - 1);
        if (trim(v).empty())
          el.fail("attribute 'efforts': empty list (want efforts in 1.." + most + ", e.g. \"" +
                  (std::stoull(most) > 4 ? "1,4," : "1,") + most + "\")");
        for (const auto& part : split(v, ',')) {
          std::uint64_t x = 0;
          if (!parse_u64(part, x) || x < 1 || x > std::stoull(most))
            el.fail("attribute 'efforts': '" + part + "' is not a training effort in 1.." + most);
          // A repeat would evaluate the same cells twice and double their trial counts.
          if (std::find(c.efforts.begin(), c.efforts.end(), static_cast<int>(x)) != c.efforts.end())
            el.fail("attribute 'efforts': '" + part + "' given twice");
          c.efforts.push_back(static_cast<int>(x));
        }
      }
      c.trials = el.integer("trials", c.trials, 1, 1000000);
      c.first_trial_seed = static_cast<std::uint64_t>(el.number("first_seed", 0, 0, 1e15));
    } else if (name == "experience_filter") {
      Element el(e, file, {"kernel", "sigma", "lengthscale", "per_axis", "coverage_aware"});
      const std::string ca = el.text("coverage_aware", "false");
      if (ca != "true" && ca != "false") el.fail("attribute 'coverage_aware': want true or false");
      c.coverage_aware = ca == "true";
      const std::string k = el.text("kernel", "gaussian");
      if (k != "gaussian") el.fail("attribute 'kernel': '" + k + "': the protocol's filter is gaussian");
      c.sigma = el.number("sigma", c.sigma, 1e-9, 1e9);
      const std::string l = el.text("lengthscale", "1");
      if (l == "fitted") c.kernel = KernelChoice::fitted;
      else c.lengthscale = el.number("lengthscale", 1, 1e-9, 1e9);
      const std::string pa = el.text("per_axis", "false");
      if (pa != "true" && pa != "false") el.fail("attribute 'per_axis': want true or false");
      c.per_axis_fit = pa == "true";
    } else if (name == "entire_dataset") {
      Element el(e, file, {"variant"});
      const std::string v = el.text("variant", "pooled");
      if (v == "pooled") c.entire = EntireVariant::pooled;
      else if (v == "mean") c.entire = EntireVariant::mean;
      else el.fail("attribute 'variant': '" + v + "': want pooled or mean");
    } else if (name == "statistics") {
      Element el(e, file, {"bootstrap_samples", "bootstrap_seed", "confidence"});
      c.bootstrap_samples = el.integer("bootstrap_samples", c.bootstrap_samples, 1, 10000000);
      c.bootstrap_seed = static_cast<std::uint64_t>(el.number("bootstrap_seed", 2023, 0, 1e15));
      c.confidence = el.number("confidence", c.confidence, 0.5, 0.999);
    } else {
      throw std::runtime_error(file + ":" + std::to_string(e->GetLineNum()) + ": unknown element <" +
                               name + ">");
    }
  }
  if (holdout_all) c.holdouts = c.training_envs;
  if (c.holdouts.empty())
    throw std::runtime_error(file + ":" + std::to_string(root->GetLineNum()) +
                             ": <evaluation>: attribute 'holdout': the default holdout no-low-normal is not an "
                             "environment of " + (world.empty() ? std::string("the world") : "world " + world) +
                             " (" + environments.describe() + "): name one");
  // Checked here, before any work (issue 10: these failed only after the
  // whole training stage, without a line).
  c.training_at =
      training_line ? "<training> at line " + std::to_string(training_line) : std::string("the default <training>");
  check_holdouts(c, file + ":" + std::to_string(holdout_line ? holdout_line : root->GetLineNum()) +
                        ": <evaluation>: attribute 'holdout'",
                 file + ":" + std::to_string(efforts_line ? efforts_line : root->GetLineNum()) +
                     ": <evaluation>: attribute 'efforts'");
  if (!have_world)
    throw std::runtime_error(file + ":" + std::to_string(root->GetLineNum()) +
                             ": <experiment> needs a <world file=\"...\"/>");
  return c;
}

}  // namespace

}  // namespace efsim::experiment
