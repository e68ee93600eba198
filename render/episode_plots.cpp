// Trace CSV parsing and the episode profile charts (see episode_plots.h).
#include "render/episode_plots.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "render/colours.h"
#include "render/image.h"
#include "render/svg_plot.h"

namespace efsim::render {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      f.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  f.push_back(cur);
  return f;
}

[[noreturn]] void fail(const std::string& name, int line, const std::string& msg) {
  throw std::runtime_error(name + ":" + std::to_string(line) + ": " + msg);
}

double to_number(const std::string& s, const std::string& name, int line, const std::string& col) {
  double v = 0;
  const auto* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  if (s.empty() || r.ec != std::errc() || r.ptr != end || std::isnan(v))
    fail(name, line, "column '" + col + "': not a number: '" + s + "'");
  return v;
}

int to_label(const std::string& s, const std::vector<std::string>& names, const std::string& name,
             int line, const std::string& col) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (s == names[k] || s == std::to_string(k)) return static_cast<int>(k);
  std::string want;
  for (const auto& n : names) want += (want.empty() ? "" : "|") + n;
  fail(name, line, "column '" + col + "': unknown value '" + s + "' (want " + want + ")");
}

const std::vector<std::string> kPositions = {"before", "at", "inside", "after"};
const std::vector<std::string> kActions = {"stop", "edge", "go"};

}  // namespace

EpisodeTrace parse_trace_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  int lineno = 0;
  if (!std::getline(in, line)) fail(name, 1, "empty file (want a header line)");
  ++lineno;
  const auto header = split(line);
  std::map<std::string, std::size_t> col;
  for (std::size_t k = 0; k < header.size(); ++k) col[header[k]] = k;
  for (const auto& c : kTraceColumns)
    if (!col.count(c)) fail(name, 1, "missing column '" + c + "'");
  EpisodeTrace tr;
  std::map<std::string, std::vector<double>*> numeric = {
      {"t", &tr.t},         {"x", &tr.x},         {"y", &tr.y},
      {"yaw", &tr.yaw},     {"speed", &tr.speed}, {"accel", &tr.accel},
      {"visibility", &tr.visibility}, {"num_dcs", &tr.num_dcs},
      {"nearest_rival_distance", &tr.nearest_rival_distance}};
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line == "\r") continue;
    const auto f = split(line);
    if (f.size() != header.size())
      fail(name, lineno, "expected " + std::to_string(header.size()) + " fields, got " +
                             std::to_string(f.size()));
    for (auto& [c, vec] : numeric) {
      const std::string& s = f[col[c]];
      // The nearest rival distance is empty/inf when no rival exists.
      if (c == "nearest_rival_distance" && (s.empty() || s == "inf")) {
        vec->push_back(INFINITY);
        continue;
      }
      vec->push_back(to_number(s, name, lineno, c));
    }
    tr.ego_pos.push_back(to_label(f[col["ego_pos"]], kPositions, name, lineno, "ego_pos"));
    tr.action.push_back(to_label(f[col["action"]], kActions, name, lineno, "action"));
    if (tr.t.size() >= 2 && !(tr.t.back() > tr.t[tr.t.size() - 2]))
      fail(name, lineno, "column 't': time must increase");
  }
  if (tr.t.empty()) fail(name, lineno, "no data rows");
  return tr;
}

EpisodeTrace read_trace_csv(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_trace_csv(ss.str(), path.string());
}

std::vector<std::filesystem::path> write_episode_plots(const std::filesystem::path& dir,
                                                       const std::filesystem::path& out) {
  const auto tr = read_trace_csv(dir / "trace.csv");
  std::string tag;
  if (const auto ep = dir / "episode.json"; std::filesystem::exists(ep)) {
    std::ifstream in(ep);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
      throw std::runtime_error(ep.string() + ": invalid JSON: " + e.what());
    }
    for (const char* key : {"env", "seed", "outcome"})
      if (j.is_object() && j.contains(key)) {
        const auto& v = j[key];
        tag += (tag.empty() ? "" : ", ") + std::string(key) + " " +
               (v.is_string() ? v.get<std::string>() : v.dump());
      }
  }
  const std::string suffix = tag.empty() ? "" : " (" + tag + ")";
  std::filesystem::create_directories(out);
  std::vector<std::filesystem::path> written;
  auto emit = [&](const std::string& file, const std::string& svg) {
    write_text_file(out / file, svg);
    written.push_back(out / file);
  };

  LineChart speed;
  speed.title = "Speed profile" + suffix;
  speed.x_label = "time [s]";
  speed.y_label = "speed [km/h]";
  speed.y_min = 0;
  Series sp{"ego speed", tr.t, {}, {}, colours::ego};
  for (double v : tr.speed) sp.y.push_back(v * 3.6);
  speed.series.push_back(sp);
  emit("speed_profile.svg", line_chart_svg(speed));

  LineChart time;
  time.title = "Time profile: ego position" + suffix;
  time.x_label = "time [s]";
  time.y_label = "ego position";
  time.y_categories = {{0, "before"}, {1, "at"}, {2, "inside"}, {3, "after"}};
  Series pos{"ego_pos", tr.t, {}, {}, colours::ego, true};
  for (int p : tr.ego_pos) pos.y.push_back(p);
  time.series.push_back(pos);
  emit("time_profile.svg", line_chart_svg(time));

  LineChart vis;
  vis.title = "Visibility profile" + suffix;
  vis.x_label = "time [s]";
  vis.y_label = "visible fraction";
  vis.y_min = 0;
  vis.y_max = 1;
  vis.series.push_back({"visibility", tr.t, tr.visibility, {}, colours::action_go});
  emit("visibility_profile.svg", line_chart_svg(vis));

  TimelineChart tl;
  tl.title = "Applied action" + suffix;
  const double dt = tr.t.size() >= 2 ? tr.t[1] - tr.t[0] : 0.05;
  for (std::size_t i = 0; i < tr.t.size(); ++i) {
    const double t1 = i + 1 < tr.t.size() ? tr.t[i + 1] : tr.t[i] + dt;
    if (!tl.segments.empty() && tl.segments.back().label == kActions[tr.action[i]])
      tl.segments.back().t1 = t1;
    else
      tl.segments.push_back({tr.t[i], t1, kActions[tr.action[i]], colours::for_action(tr.action[i])});
  }
  for (int a = 0; a < 3; ++a) tl.legend.push_back({kActions[a], colours::for_action(a)});
  emit("action_timeline.svg", timeline_svg(tl));
  return written;
}

}  // namespace efsim::render
