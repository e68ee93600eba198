#include "render/report.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "render/colours.h"
#include "render/episode_figure.h"
#include "render/policy_figure.h"
#include "render/policy_map.h"
#include "render/svg_plot.h"

namespace efsim::render {
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error(p.string() + ": cannot read (is this an efsim experiment results folder?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

using Row = std::map<std::string, std::string>;

// table1.csv as rows keyed by column name; FILE:LINE errors for short rows.
std::vector<Row> read_table(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::string line;
  std::vector<std::string> header;
  std::vector<Row> rows;
  std::size_t n = 0;
  const auto split = [](const std::string& l) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (!l.empty() && l.back() == ',') f.emplace_back();
    return f;
  };
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      header = split(line);
      for (const char* need : {"holdout", "method", "effort", "n", "collision_risk_mean", "collision_risk_std",
                               "discomfort_mean", "discomfort_std", "time_taken_mean", "time_taken_std"})
        if (std::find(header.begin(), header.end(), need) == header.end())
          throw std::runtime_error(p.string() + ":1: missing column '" + need + "'");
      continue;
    }
    const auto f = split(line);
    if (f.size() != header.size())
      throw std::runtime_error(p.string() + ":" + std::to_string(n) + ": expected " + std::to_string(header.size()) +
                               " fields, found " + std::to_string(f.size()));
    Row r;
    for (std::size_t i = 0; i < f.size(); ++i) r[header[i]] = f[i];
    rows.push_back(r);
  }
  if (header.empty()) throw std::runtime_error(p.string() + ":1: empty table");
  return rows;
}

double num(const Row& r, const std::string& k) {
  const auto it = r.find(k);
  return it == r.end() || it->second.empty() ? 0.0 : std::stod(it->second);
}

std::string fmt(double x, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string display(const std::string& m) {
  if (m == "experience-filter") return "Experience Filter";
  if (m == "experience-filter-fitted") return "Experience Filter (fitted ℓ)";
  if (m == "entire-dataset") return "Entire dataset";
  if (m == "nearest-neighbour") return "Nearest neighbour";
  if (m == "explicit-training") return "Explicit training";
  return m;
}

// A method's ink and marker in the charts (render/colours.h: no chromatic
// colour, they all mean something else): black or grey, five shapes.
struct MethodStyle {
  Rgba colour;
  int marker;
};
MethodStyle method_style(const std::string& m) {
  if (m == "experience-filter") return {colours::series_black, 0};
  if (m == "experience-filter-fitted") return {colours::series_grey, 0};
  if (m == "experience-filter-counts") return {colours::series_black, 4};
  if (m == "entire-dataset") return {colours::series_black, 1};
  if (m == "nearest-neighbour") return {colours::series_grey, 2};
  return {colours::series_grey, 3};
}

const char* const kMetrics[][2] = {
    {"collision_risk", "collision risk"}, {"discomfort", "discomfort"}, {"time_taken", "time taken"}};

}  // namespace

std::vector<fs::path> write_report(const ReportOptions& o) {
  const auto rows = read_table(o.results / "table1.csv");
  const auto summary_text = slurp(o.results / "summary.json");
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(summary_text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error((o.results / "summary.json").string() + ": malformed JSON: " + e.what());
  }
  std::vector<std::string> holdouts;
  for (const auto& r : rows)
    if (std::find(holdouts.begin(), holdouts.end(), r.at("holdout")) == holdouts.end())
      holdouts.push_back(r.at("holdout"));
  // The section the charts and pictures describe: the pooled one when there are many.
  const std::string main_holdout =
      std::find(holdouts.begin(), holdouts.end(), "all") != holdouts.end() ? "all" : holdouts.front();
  const std::string sample_env = main_holdout == "all" ? holdouts.front() : main_holdout;
  int max_effort = 0;
  for (const auto& r : rows) max_effort = std::max(max_effort, static_cast<int>(num(r, "effort")));

  const fs::path files_dir = o.html.parent_path() / (o.html.stem().string() + "_files");
  fs::create_directories(files_dir);
  std::vector<fs::path> written;
  const std::string rel = files_dir.filename().string() + "/";

  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>efsim: Table I report</title>\n"
       "<style>body{font-family:sans-serif;max-width:1500px;margin:2em auto;color:#222}"
       "table{border-collapse:collapse;margin:1em 0;font-size:13px}td,th{border:1px solid #ccc;padding:3px 7px;"
       "text-align:right;white-space:nowrap}th{background:#eee}td.l{text-align:left}"
       ".charts{display:flex;flex-wrap:wrap;gap:6px}.charts svg{width:32.5%;min-width:380px;height:auto}"
       ".sample{display:inline-block;vertical-align:top;margin:0.5em}"
       // Verdicts in neutrals and type (render/colours.h: green and red would
       // mean go and stop): holds bold, does not hold on grey, undecided italic.
       ".holds{font-weight:bold}.does-not-hold{background:#d9d9d9}.undecided{font-style:italic}figure{display:inline-block;margin:0.5em}"
       "figcaption{font-size:13px;text-align:center}img{max-width:100%}</style></head><body>\n";
  h += "<h1>efsim: the Experience Filter experiment (paper Table I)</h1>\n";
  if (fs::exists(o.results / "run.json")) {
    const auto run = nlohmann::json::parse(slurp(o.results / "run.json"), nullptr, false);
    if (!run.is_discarded())
      h += "<p>efsim " + esc(run.value("efsim_version", "")) + ", config <code>" + esc(run.value("config", "")) +
           "</code>, " + fmt(run.value("wall_seconds", 0.0), 1) + " s wall.</p>\n";
  }
  h += "<p>Normalized metrics (each divided by its largest value over the holdout's evaluation trials), "
       "mean ± std; lower is better. The paper's CARLA numbers are beside ours.</p>\n";

  for (const auto& hold : holdouts) {
    h += "<h2>Held-out environment: " + esc(hold) + "</h2>\n<table><tr><th>method</th><th>E</th>";
    for (const auto& m : kMetrics) h += std::string("<th>") + m[1] + "</th>";
    for (const auto& m : kMetrics) h += std::string("<th>paper: ") + m[1] + "</th>";
    h += "<th>goal</th><th>collided</th><th>deadlock</th><th>timeout</th></tr>\n";
    // The best (lowest) mean per metric column is bold, over whatever methods the rows hold.
    std::map<std::string, double> best;
    for (const auto& r : rows)
      if (r.at("holdout") == hold)
        for (const auto& m : kMetrics) {
          const double v = num(r, std::string(m[0]) + "_mean");
          if (!best.count(m[0]) || v < best[m[0]]) best[m[0]] = v;
        }
    for (const auto& r : rows) {
      if (r.at("holdout") != hold) continue;
      h += "<tr><td class=\"l\">" + esc(display(r.at("method"))) + "</td><td>" +
           (r.at("effort") == "0" ? std::string("−") : esc(r.at("effort"))) + "</td>";
      for (const auto& m : kMetrics) {
        const double v = num(r, std::string(m[0]) + "_mean");
        const std::string cell = fmt(v) + " ± " + fmt(num(r, std::string(m[0]) + "_std"));
        h += "<td>" + (v == best[m[0]] ? "<b>" + cell + "</b>" : cell) + "</td>";
      }
      for (const auto& m : kMetrics) {
        const auto it = r.find(std::string("paper_") + m[0] + "_mean");
        h += "<td>" + (it != r.end() && !it->second.empty()
                           ? it->second + " ± " + r.at(std::string("paper_") + m[0] + "_std")
                           : std::string()) + "</td>";
      }
      for (const char* k : {"goals", "collisions", "deadlocks", "timeouts"})
        h += "<td>" + (r.count(k) ? esc(r.at(k)) : std::string()) + (std::string(k) == "goals" ? "/" + esc(r.at("n")) : "") + "</td>";
      h += "</tr>\n";
    }
    h += "</table>\n";
  }

  h += "<h2>The paper's claims on our data</h2>\n<table><tr><th>claim</th><th>metric</th><th>mean difference</th>"
       "<th>interval</th><th>pairs</th><th>verdict</th></tr>\n";
  for (const auto& c : summary.value("claims", nlohmann::json::array())) {
    if (!c.contains("metrics")) continue;
    for (const auto& m : kMetrics) {
      if (!c["metrics"].contains(m[0])) continue;
      const auto& j = c["metrics"][m[0]];
      if (!j.contains("ci")) continue;
      const std::string v = j.value("verdict", "");
      std::string cls = v;
      std::replace(cls.begin(), cls.end(), ' ', '-');
      h += "<tr><td class=\"l\">" + esc(c.value("title", c.value("statement", ""))) + "</td><td class=\"l\">" + m[1] +
           "</td><td>" + fmt(j["mean_difference"].get<double>()) + "</td><td>[" + fmt(j["ci"][0].get<double>()) +
           ", " + fmt(j["ci"][1].get<double>()) + "]</td><td>" + std::to_string(j.value("pairs", 0)) +
           "</td><td class=\"" + cls + "\">" + esc(v) + "</td></tr>\n";
    }
  }
  h += "</table>\n";

  // Charts: each metric against training effort, one line per method.
  h += "<h2>Metrics against training effort (" + esc(main_holdout) + ")</h2>\n"
       "<p>Solid lines with ± std bars: ours. Dashed: the paper's CARLA numbers for the same method, where the "
       "results carry them. Explicit training: its mean as a line, ± std as a band.</p>\n<div class=\"charts\">\n";
  for (const auto& m : kMetrics) {
    LineChart chart;
    chart.title = std::string(m[1]) + " (normalized) vs training effort";
    chart.x_label = "training effort E";
    chart.y_label = m[1];
    std::map<std::string, Series> by_method, paper_by_method;
    double explicit_mean = -1, explicit_std = 0;
    for (const auto& r : rows) {
      if (r.at("holdout") != main_holdout) continue;
      const std::string method = r.at("method");
      if (method == "explicit-training") {
        explicit_mean = num(r, std::string(m[0]) + "_mean");
        explicit_std = num(r, std::string(m[0]) + "_std");
        continue;
      }
      auto& s = by_method[method];
      s.name = method == "experience-filter-fitted" ? "EF (fitted ℓ)" : display(method);
      s.colour = method_style(method).colour;
      s.marker = method_style(method).marker;
      s.markers = true;
      s.x.push_back(num(r, "effort"));
      s.y.push_back(num(r, std::string(m[0]) + "_mean"));
      s.y_err.push_back(num(r, std::string(m[0]) + "_std"));
      // The paper's value for this method and effort, when the results hold one.
      if (const auto it = r.find(std::string("paper_") + m[0] + "_mean"); it != r.end() && !it->second.empty()) {
        auto& p = paper_by_method[method];
        p.name = "paper: " + s.name;
        p.colour = s.colour;
        p.marker = s.marker;
        p.markers = true;  // hollow would be ambiguous with the ring: the same shape, dashed
        p.dashed = true;
        p.x.push_back(num(r, "effort"));
        p.y.push_back(std::stod(it->second));
      }
    }
    double lo = 1e9, hi = -1e9;
    for (const auto& [name, s] : by_method)
      for (double x : s.x) lo = std::min(lo, x), hi = std::max(hi, x);
    // Methods side by side around each effort, so their error bars do not
    // hide each other.
    const double dodge = by_method.size() > 1 ? 0.35 * (hi > lo ? (hi - lo) / 8.0 : 1.0) : 0.0;
    double k = -0.5 * static_cast<double>(by_method.size() - 1);
    for (auto& [name, s] : by_method) {
      for (double& x : s.x) x += k * dodge;
      k += 1;
      chart.series.push_back(s);
    }
    if (lo <= hi) {
      const double pad = hi > lo ? (hi - lo) / 8.0 : 1.0;
      chart.x_min = lo - pad;
      chart.x_max = hi + pad;
    }
    chart.y_min = 0;  // normalized metrics: show the scale from 0
    for (auto& [name, p] : paper_by_method) chart.series.push_back(p);
    if (explicit_mean >= 0 && lo <= hi) {
      Series e;
      e.name = "Explicit training";
      e.colour = colours::series_band;
      e.x = {chart.x_min.value_or(lo), chart.x_max.value_or(hi)};
      e.y = {explicit_mean, explicit_mean};
      e.y_err = {explicit_std, explicit_std};
      e.band = true;  // a reference level, not data points at two efforts
      chart.series.push_back(e);
    }
    h += line_chart_svg(chart) + "\n";
  }
  h += "</div>\n";

  // Policy maps of the prior, the Experience Filter at the largest effort and
  // the explicitly trained model (paper Fig. 4).
  struct MapSource {
    std::string caption;
    fs::path model;  // empty: the prior
  };
  std::vector<MapSource> maps{{"prior model", {}}};
  const fs::path ef = o.results / "models" / sample_env / ("experience-filter-E" + std::to_string(max_effort) + ".json");
  if (fs::exists(ef)) maps.push_back({"Experience Filter, E = " + std::to_string(max_effort) + " (" + sample_env + ")", ef});
  const fs::path ex = o.results / "models" / sample_env / "explicit-training.json";
  if (fs::exists(ex)) maps.push_back({"Explicit training (" + sample_env + ")", ex});
  h += "<h2>Policy maps: ego at the stop sign, line of sight no, rival normal (paper Fig. 4)</h2>\n";
  {
    std::vector<PolicyPanel> panels;
    for (const auto& m : maps) {
      const planner::Pomdp pomdp =
          m.model.empty() ? planner::make_stop_uncontrolled() : planner::load_model_pomdp(m.model.string());
      panels.push_back({m.caption, planner::solve_qmdp(pomdp), PolicyMapOptions{}});
    }
    // One figure, the panels side by side with a shared legend; the SVG and
    // PDF beside it for papers.
    for (const auto& f : write_policy_figure(panels, files_dir, "policy_maps", parse_formats("png,svg,pdf")))
      written.push_back(f);
    h += "<figure><img src=\"" + esc(rel + "policy_maps.png") + "\" alt=\"policy maps\" style=\"max-width:" +
         std::to_string(static_cast<int>(std::min<std::size_t>(maps.size(), 3) * 400 + 120)) +
         "px\"><figcaption>" + "also as <a href=\"" + esc(rel + "policy_maps.svg") + "\">SVG</a> and <a href=\"" +
         esc(rel + "policy_maps.pdf") + "\">PDF</a></figcaption></figure>\n";
  }

  // Snapshots of one evaluation episode per method, at the largest effort.
  if (o.snapshots) {
    h += "<h2>A sample episode per method (" + esc(sample_env) + ", seed " + std::to_string(o.snapshot_seed) + ")</h2>\n";
    // Whatever methods the results hold (in table order); each method's
    // sample is one block here, so a link (e.g. to an episode viewer page)
    // can be added in this one place.
    std::vector<std::string> methods;
    for (const auto& r : rows)
      if (std::find(methods.begin(), methods.end(), r.at("method")) == methods.end()) methods.push_back(r.at("method"));
    std::vector<EpisodeCurve> curves;  // the sample episodes' profiles, one line style per method
    for (const std::string& method : methods) {
      fs::path model = o.results / "models" / sample_env / (method + "-E" + std::to_string(max_effort) + ".json");
      if (!fs::exists(model)) model = o.results / "models" / sample_env / (method + ".json");
      if (!fs::exists(model)) continue;
      const std::string video = "episode_" + method + ".mp4";
      const SampleEpisode sample = o.snapshots(sample_env, o.snapshot_seed, model, files_dir / video);
      const auto& frames = sample.frames;
      if (!sample.trace.t.empty() && curves.size() < kMaxEpisodeCurves)
        curves.push_back({display(method), sample.trace, sample.goal_reached});
      if (frames.empty()) continue;
      std::vector<Image> images;
      std::vector<std::string> captions;
      for (const auto& [caption, image] : frames) {
        captions.push_back(caption);
        images.push_back(image);
      }
      ContactSheetOptions cs;
      cs.columns = static_cast<int>(std::min<std::size_t>(images.size(), 2));
      cs.thumb_width = images.front().width;
      const std::string name = "episode_" + method + ".png";
      write_png(files_dir / name, contact_sheet(images, captions, cs));
      written.push_back(files_dir / name);
      h += "<div class=\"sample\"><h3>" + esc(display(method)) + "</h3><img src=\"" + esc(rel + name) +
           "\" alt=\"episode snapshots\">";
      if (fs::exists(files_dir / video)) {
        written.push_back(files_dir / video);
        h += "<br><video controls muted preload=\"metadata\" width=\"640\" src=\"" + esc(rel + video) + "\"></video>";
      }
      if (o.viewer) {  // the same episode in the interactive viewer (efsim view)
        const std::string page = "episode_" + method + ".html";
        write_text_file(files_dir / page, o.viewer(sample_env, o.snapshot_seed, model));
        written.push_back(files_dir / page);
        h += "<p><a href=\"" + esc(rel + page) + "\">Open this episode in the viewer</a> (scrub, click a rival to see "
             "what its decision component believed)</p>";
      }
      h += "</div>\n";
    }
    if (!curves.empty()) {
      for (const auto& f : write_episode_figure(curves, files_dir, "sample_profiles", parse_formats("png,svg,pdf")))
        written.push_back(f);
      h += "<h3>Speed, position and visibility of the sample episode per method</h3><figure><img src=\"" +
           esc(rel + "sample_profiles.png") + "\" alt=\"sample episode profiles\" style=\"max-width:900px\">"
           "<figcaption>also as <a href=\"" + esc(rel + "sample_profiles.svg") + "\">SVG</a> and <a href=\"" +
           esc(rel + "sample_profiles.pdf") + "\">PDF</a></figcaption></figure>\n";
    }
  }
  h += "</body></html>\n";
  write_text_file(o.html, h);
  written.insert(written.begin(), o.html);
  return written;
}

}  // namespace efsim::render
