// Model files (JSON): writing with a fixed layout and key order, reading with
// the SPEC §8 checks, and turning a model into a QMDP-ready POMDP.
//
// The StopUncontrolledParams are (de)serialized here field by field (planner-core
// had no JSON for them when this was written); missing keys keep the SPEC
// default, unknown keys are an error.
#include "planner/atomic_file.h"
#include "planner/model_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

namespace efsim::planner {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr const char* kFormat = "efsim-model";
constexpr int kVersion = 1;
constexpr double kRowTolerance = 1e-9;


ojson params_to_json(const StopUncontrolledParams& p) {
  ojson j = ojson::object();
  for (const auto& f : kStopUncontrolledParams) {
    if (!std::isfinite(f.get(p)))
      throw std::invalid_argument(std::string("model file: cannot write params.") + f.name + " = " +
                                  std::to_string(f.get(p)) + " (not finite)");
    j[f.name] = f.get(p);
  }
  return j;
}

// A number written as an integer when it is one (counts stay readable).
// The reader refuses non-finite numbers (JSON has none: nlohmann writes
// null), so the writer refuses them too (issue 10: prior_count inf).
ojson number(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("model file: cannot write the non-finite number " + std::to_string(v));
  if (std::floor(v) == v && std::fabs(v) < 9.007199254740992e15) return static_cast<std::int64_t>(v);
  return v;
}

class Reader {
 public:
  explicit Reader(std::string name) : name_(std::move(name)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& msg) const {
    throw std::invalid_argument(name_ + ": " + field + ": " + msg);
  }
  double num(const json& j, const std::string& field) const {
    if (!j.is_number()) fail(field, "want a number, got " + std::string(j.type_name()));
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(field, "not a finite number");
    return v;
  }
  int index(const json& j, const std::string& field, int n) const {
    if (!j.is_number_integer()) fail(field, "want an integer, got " + j.dump());
    const auto v = j.get<std::int64_t>();
    if (v < 0 || v >= n) fail(field, std::to_string(v) + " out of range 0.." + std::to_string(n - 1));
    return static_cast<int>(v);
  }
  double probability(const json& j, const std::string& field) const {
    const double p = num(j, field);
    if (p < 0 || p > 1) fail(field, "probability " + j.dump() + " outside [0,1]");
    return p;
  }
  const json& array(const json& j, const std::string& field, std::size_t size = 0) const {
    if (!j.is_array()) fail(field, "want an array, got " + std::string(j.type_name()));
    if (size && j.size() != size) fail(field, "want " + std::to_string(size) + " elements, got " + std::to_string(j.size()));
    return j;
  }
  std::string str(const json& j, const std::string& field) const {
    if (!j.is_string()) fail(field, "want a string, got " + std::string(j.type_name()));
    return j.get<std::string>();
  }
  EnvironmentSpace space(const json& j) const {
    if (!j.is_object()) fail("environments", "want an object {visibility, density, behavior}");
    for (const auto& [key, value] : j.items())
      if (key != "visibility" && key != "density" && key != "behavior") fail("environments", "unknown key '" + key + "'");
    EnvironmentSpace s;
    const std::pair<const char*, std::vector<AxisValue>*> axes[] = {
        {"visibility", &s.visibility}, {"density", &s.density}, {"behavior", &s.behavior}};
    for (const auto& [axis, values] : axes) {
      const std::string f = std::string("environments.") + axis;
      if (!j.contains(axis)) fail(f, "missing");
      const auto& a = array(j[axis], f);
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string fi = f + "[" + std::to_string(i) + "]";
        const auto& v = array(a[i], fi, 2);
        values->push_back({str(v[0], fi + ".name"), num(v[1], fi + ".coord")});
      }
    }
    try {
      s.check();
    } catch (const std::exception& e) {
      fail("environments", e.what());
    }
    return s;
  }
  StopUncontrolledParams params(const json& j) const {
    if (!j.is_object()) fail("params", "want an object");
    StopUncontrolledParams p;
    for (const auto& [key, value] : j.items()) {
      bool known = false;
      for (const auto& f : kStopUncontrolledParams)
        if (key == f.name) {
          f.set(p, num(value, "params." + key));
          known = true;
        }
      if (!known) fail("params", "unknown key '" + key + "'");
    }
    try {
      p.validate();
    } catch (const std::exception& e) {
      fail("params", e.what());
    }
    return p;
  }

 private:
  std::string name_;
};

std::string row_label(int s, int a) {
  return "state " + std::to_string(s) + " (" + stop_uncontrolled_space().name(s) + "), action " +
         action_name(static_cast<Action>(a));
}

}  // namespace

bool same_params(const StopUncontrolledParams& a, const StopUncontrolledParams& b) {
  for (const auto& f : kStopUncontrolledParams)
    if (f.get(a) != f.get(b)) return false;
  return true;
}

ModelFile ModelFile::learned(const std::string& env, const TransitionCounts& counts, double prior_count,
                             const StopUncontrolledParams& params) {
  return learned(EnvironmentSpace::paper(), env, counts, prior_count, params);
}

ModelFile ModelFile::learned(const EnvironmentSpace& space, const std::string& env, const TransitionCounts& counts,
                             double prior_count, const StopUncontrolledParams& params) {
  ModelFile m;
  m.kind = Kind::learned;
  m.env = env;
  m.space = space;
  m.coordinates = space.coordinates(space.parse(env));
  m.params = params;
  m.prior_count = prior_count;
  m.counts = counts;
  return m;
}

std::vector<SparseRows> posterior_mean(const TransitionCounts& counts, double prior_count,
                                       const std::vector<SparseRows>& prior_T) {
  if (!(prior_count > 0) || !std::isfinite(prior_count))
    throw std::invalid_argument("prior_count: " + std::to_string(prior_count) + " must be > 0");
  std::vector<SparseRows> T;
  const auto& m = counts.entries();
  for (int a = 0; a < static_cast<int>(prior_T.size()); ++a) {
    const std::size_t n = prior_T[a].rows();
    std::vector<std::vector<double>> dense(n, std::vector<double>(n, 0.0));
    for (std::size_t s = 0; s < n; ++s) {
      auto& row = dense[s];
      for (const auto& e : prior_T[a].row(s)) row[e.col] = prior_count * e.p;
      double total = prior_count;
      for (auto it = m.lower_bound({static_cast<int>(s), a, 0});
           it != m.end() && it->first.s == static_cast<int>(s) && it->first.a == a; ++it) {
        row[it->first.next] += it->second;
        total += it->second;
      }
      for (auto& v : row) v /= total;
    }
    T.push_back(SparseRows::from_dense(dense));
  }
  return T;
}

std::vector<SparseRows> transition_table(const ModelFile& model) {
  if (model.kind == ModelFile::Kind::filtered) return model.T;
  return posterior_mean(model.counts, model.prior_count, make_stop_uncontrolled(model.params).T);
}

Pomdp to_pomdp(const ModelFile& model) {
  Pomdp p = make_stop_uncontrolled(model.params);
  p.T = transition_table(model);
  p.validate();
  return p;
}

std::string model_to_json_text(const ModelFile& model) {
  // Top-level keys one per line, array entries one per line, values dumped
  // compactly by nlohmann (shortest round-trippable doubles): deterministic.
  std::vector<std::pair<std::string, std::string>> fields;  // key, dumped scalar/object
  std::vector<std::pair<std::string, std::vector<std::string>>> arrays;
  auto put = [&](const std::string& k, const ojson& v) { fields.emplace_back(k, v.dump()); };
  put("format", kFormat);
  put("version", kVersion);
  const bool learned = model.kind == ModelFile::Kind::learned;
  put("kind", learned ? "learned" : "filtered");
  put("env", model.env);
  put("coordinates", ojson::array({number(model.coordinates[0]), number(model.coordinates[1]),
                                   number(model.coordinates[2])}));
  if (model.space != EnvironmentSpace::paper()) {
    ojson sp = ojson::object();
    const std::pair<const char*, const std::vector<AxisValue>*> axes[] = {
        {"visibility", &model.space.visibility}, {"density", &model.space.density}, {"behavior", &model.space.behavior}};
    for (const auto& [axis, values] : axes) {
      ojson a = ojson::array();
      for (const auto& v : *values) a.push_back(ojson::array({v.name, number(v.coord)}));
      sp[axis] = a;
    }
    put("environments", sp);
  }
  std::string out = "{\n";
  auto emit = [&](const std::string& k, const std::string& v, bool last) {
    out += "  " + ojson(k).dump() + ": " + v + (last ? "\n" : ",\n");
  };
  auto emit_array = [&](const std::string& k, const std::vector<std::string>& items, bool last) {
    if (items.empty()) return emit(k, "[]", last);
    out += "  " + ojson(k).dump() + ": [\n";
    for (std::size_t i = 0; i < items.size(); ++i) out += "    " + items[i] + (i + 1 < items.size() ? ",\n" : "\n");
    out += last ? "  ]\n" : "  ],\n";
  };
  for (const auto& [k, v] : fields) emit(k, v, false);
  if (learned) {
    emit("prior_count", number(model.prior_count).dump(), false);
    emit("params", params_to_json(model.params).dump(), false);
    std::vector<std::string> items;
    for (const auto& [key, m] : model.counts.entries())
      items.push_back(ojson::array({key.s, key.a, key.next, number(m)}).dump());
    emit_array("counts", items, true);
  } else {
    emit("method", ojson(model.method).dump(), false);
    emit("sigma", number(model.sigma).dump(), false);
    ojson ls = ojson::array();
    for (double l : model.lengthscales) ls.push_back(number(l));
    emit("lengthscales", ls.dump(), false);
    std::vector<std::string> src;
    for (const auto& s : model.sources) src.push_back(ojson{{"name", s.name}, {"weight", number(s.weight)}}.dump());
    emit_array("sources", src, false);
    emit("params", params_to_json(model.params).dump(), false);
    std::vector<std::string> rows;
    for (std::size_t s = 0; !model.T.empty() && s < model.T[0].rows(); ++s)
      for (std::size_t a = 0; a < model.T.size(); ++a) {
        ojson entries = ojson::array();
        for (const auto& e : model.T[a].row(s)) entries.push_back(ojson::array({e.col, number(e.p)}));
        rows.push_back(ojson::array({s, a, entries}).dump());
      }
    emit_array("T", rows, true);
  }
  out += "}\n";
  return out;
}

namespace {

// Parses JSON, turning nlohmann's byte offset (1-based, the byte that
// failed) into "NAME:LINE: malformed JSON: syntax error ...".
json parse_json_text(const std::string& text, const std::string& name) {
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    const std::size_t upto = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    const auto line = 1 + std::count(text.begin(), text.begin() + upto, '\n');
    const std::string what = e.what();
    const auto pos = what.find("syntax error");
    throw std::runtime_error(name + ":" + std::to_string(line) + ": malformed JSON: " +
                             (pos == std::string::npos ? what : what.substr(pos)));
  } catch (const json::out_of_range&) {
    // nlohmann reports a number such as 1e999 as out_of_range without a position.
    throw std::runtime_error(name + ": malformed JSON: a number is out of the range of a double "
                             "(at most about 1.8e308)");
  }
}

}  // namespace

ModelFile model_from_json_text(const std::string& text, const std::string& name) {
  const json j = parse_json_text(text, name);
  Reader r(name);
  if (!j.is_object()) r.fail("model", "want a JSON object");
  static const std::set<std::string> common{"format", "version", "kind", "env", "coordinates", "environments",
                                            "params"};
  static const std::set<std::string> learned_keys{"prior_count", "counts"};
  static const std::set<std::string> filtered_keys{"method", "sigma", "lengthscales", "sources", "T"};
  if (!j.contains("kind")) r.fail("kind", "missing (want learned|filtered)");
  ModelFile m;
  const std::string kind = r.str(j["kind"], "kind");
  if (kind == "learned") m.kind = ModelFile::Kind::learned;
  else if (kind == "filtered") m.kind = ModelFile::Kind::filtered;
  else r.fail("kind", "'" + kind + "' (want learned|filtered)");
  const bool learned = m.kind == ModelFile::Kind::learned;
  for (const auto& [key, value] : j.items())
    if (!common.count(key) && !(learned ? learned_keys : filtered_keys).count(key))
      r.fail(key, "unknown key in a " + kind + " model");
  auto need = [&](const char* key) -> const json& {
    if (!j.contains(key)) r.fail(key, "missing");
    return j[key];
  };
  if (r.str(need("format"), "format") != kFormat) r.fail("format", "want \"efsim-model\"");
  if (r.index(need("version"), "version", kVersion + 1) != kVersion) r.fail("version", "want 1");
  m.env = r.str(need("env"), "env");
  if (j.contains("environments")) m.space = r.space(j["environments"]);
  try {
    m.coordinates = m.space.coordinates(m.space.parse(m.env));
  } catch (const std::exception& e) {
    r.fail("env", e.what());
  }
  const auto& c = r.array(need("coordinates"), "coordinates", 3);
  for (int k = 0; k < 3; ++k)
    if (r.num(c[k], "coordinates[" + std::to_string(k) + "]") != m.coordinates[k])
      r.fail("coordinates", c.dump() + " do not match env '" + m.env + "'");
  if (j.contains("params")) m.params = r.params(j["params"]);

  if (learned) {
    if (j.contains("prior_count")) m.prior_count = r.num(j["prior_count"], "prior_count");
    if (!(m.prior_count > 0)) r.fail("prior_count", "must be > 0");
    const auto& counts = r.array(need("counts"), "counts");
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const std::string f = "counts[" + std::to_string(i) + "]";
      const auto& e = r.array(counts[i], f, 4);
      const int s = r.index(e[0], f + ".s", kNumStates);
      const int a = r.index(e[1], f + ".a", kNumActions);
      const int next = r.index(e[2], f + ".s'", kNumStates);
      const double n = r.num(e[3], f + ".m");
      if (n < 0) r.fail(f + ".m", "negative count " + e[3].dump());
      if (m.counts.at(s, a, next) != 0) r.fail(f, "duplicate entry for (s,a,s')");
      m.counts.add(s, a, next, n);
    }
    return m;
  }

  m.method = r.str(need("method"), "method");
  // Every name experience_filter() writes (filter_method_name), so its output loads back.
  static const std::set<std::string> methods{"gaussian",      "nearest",     "inverse-distance",
                                             "entire-pooled", "entire-mean", "explicit",
                                             "gaussian-counts"};
  if (!methods.count(m.method)) r.fail("method", "unknown method '" + m.method + "'");
  if (j.contains("sigma")) m.sigma = r.num(j["sigma"], "sigma");
  if (!(m.sigma > 0)) r.fail("sigma", "must be > 0");
  if (j.contains("lengthscales")) {
    const auto& ls = r.array(j["lengthscales"], "lengthscales");
    for (std::size_t i = 0; i < ls.size(); ++i) {
      const double l = r.num(ls[i], "lengthscales[" + std::to_string(i) + "]");
      if (!(l > 0)) r.fail("lengthscales[" + std::to_string(i) + "]", "must be > 0");
      m.lengthscales.push_back(l);
    }
    if (ls.size() != 0 && ls.size() != 1 && ls.size() != 3) r.fail("lengthscales", "want 1 or 3 values");
  }
  const auto& src = r.array(need("sources"), "sources");
  double wsum = 0;
  for (std::size_t i = 0; i < src.size(); ++i) {
    const std::string f = "sources[" + std::to_string(i) + "]";
    if (!src[i].is_object()) r.fail(f, "want an object {name, weight}");
    for (const auto& [key, value] : src[i].items())
      if (key != "name" && key != "weight") r.fail(f, "unknown key '" + key + "'");
    if (!src[i].contains("name") || !src[i].contains("weight")) r.fail(f, "want both name and weight");
    SourceWeight w{r.str(src[i]["name"], f + ".name"), r.probability(src[i]["weight"], f + ".weight")};
    wsum += w.weight;
    m.sources.push_back(w);
  }
  if (!src.empty() && std::fabs(wsum - 1) > kRowTolerance)
    r.fail("sources", "weights sum to " + std::to_string(wsum) + " (want 1)");
  const auto& rows = r.array(need("T"), "T");
  std::vector<std::vector<std::vector<double>>> dense(
      kNumActions, std::vector<std::vector<double>>(kNumStates, std::vector<double>(kNumStates, 0.0)));
  std::vector<std::vector<bool>> seen(kNumActions, std::vector<bool>(kNumStates, false));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string f = "T[" + std::to_string(i) + "]";
    const auto& row = r.array(rows[i], f, 3);
    const int s = r.index(row[0], f + ".s", kNumStates);
    const int a = r.index(row[1], f + ".a", kNumActions);
    if (seen[a][s]) r.fail(f, "duplicate row for " + row_label(s, a));
    seen[a][s] = true;
    const auto& entries = r.array(row[2], f + ".entries");
    double sum = 0;
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const std::string fe = f + ".entries[" + std::to_string(k) + "]";
      const auto& e = r.array(entries[k], fe, 2);
      const int next = r.index(e[0], fe + ".s'", kNumStates);
      const double p = r.probability(e[1], fe + ".p");
      if (dense[a][s][next] != 0) r.fail(fe, "duplicate s' " + std::to_string(next));
      dense[a][s][next] = p;
      sum += p;
    }
    if (std::fabs(sum - 1) > kRowTolerance)
      r.fail(f, "row of " + row_label(s, a) + " sums to " + std::to_string(sum) + " (want 1)");
  }
  for (int a = 0; a < kNumActions; ++a)
    for (int s = 0; s < kNumStates; ++s)
      if (!seen[a][s]) r.fail("T", "missing the row of " + row_label(s, a));
  for (int a = 0; a < kNumActions; ++a) m.T.push_back(SparseRows::from_dense(dense[a]));
  return m;
}

void save_model(const std::string& path, const ModelFile& model) {
  write_file_atomic(path, model_to_json_text(model));
}

ModelFile load_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return model_from_json_text(ss.str(), path);
}

StopUncontrolledParams params_from_json_text(const std::string& text, const std::string& name) {
  const json j = parse_json_text(text, name);
  return Reader(name).params(j);
}

StopUncontrolledParams load_params_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return params_from_json_text(ss.str(), path);
}

Pomdp load_model_pomdp(const std::string& path) { return to_pomdp(load_model(path)); }

}  // namespace efsim::planner
