// efsim subcommands of the "render" group (see commands.h): render (episode
// snapshots), policy-map (paper Fig. 4), plot (paper Fig. 2b-d profiles).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "agents/episode.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "render/episode_figure.h"
#include "render/episode_plots.h"
#include "render/image.h"
#include "render/policy_figure.h"
#include "render/policy_map.h"
#include "render/scene_renderer.h"
#include "render/video.h"
#include "tools/efsim/commands.h"
#include "tools/experiment/episode_frames.h"
#include "worlds/world_file.h"

namespace efsim::cli {
namespace {

planner::Aggressiveness parse_aggr(const std::string& s) {
  if (s == "cautious") return planner::Aggressiveness::cautious;
  if (s == "normal") return planner::Aggressiveness::normal;
  if (s == "aggressive") return planner::Aggressiveness::aggressive;
  throw std::invalid_argument("--aggr: unknown value '" + s + "'");
}

std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || x != 'x' || w < 16 ||
      h < 16 || w > 8192 || h > 8192)
    throw std::invalid_argument("--size: want WIDTHxHEIGHT with 16..8192 each, got '" + s + "'");
  return {w, h};
}

std::vector<double> parse_times(const std::string& s) {
  std::vector<double> t;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !(v >= 0) || !std::isfinite(v)) throw std::invalid_argument("");
      t.push_back(v);
    } catch (const std::exception&) {
      throw std::invalid_argument("--at: not a time in seconds: '" + item + "'");
    }
  }
  if (t.empty()) throw std::invalid_argument("--at: no times given");
  std::sort(t.begin(), t.end());
  return t;
}

void add_render(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Run one seeded episode and write offscreen snapshots (PNG) at chosen times, "
                "plus contact_sheet.png.");
  struct Args {
    std::string world, env, model, at, view = "topdown", size = "1280x720", overlays, out, policy = "modia";
    std::string video;
    std::uint64_t seed = 0;
    double every = 0, speed = 1;
    double extent = render::FrameOptions{}.extent;
    int max_badges = render::FrameOptions{}.max_badges;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--world", a->world, "World file (XML), e.g. worlds/t_intersection.xml")->required()->check(CLI::ExistingFile);
  cmd->add_option("--env", a->env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")->required();
  cmd->add_option("--seed", a->seed, "Scenario seed")->required()->check(seed_number());
  cmd->add_option("--model", a->model, "Model file (JSON) for MODIA; default: the prior model");
  cmd->add_option("--policy", a->policy, "Ego policy: modia | always-go (ignores rivals, obeys the stop sign)")
      ->check(CLI::IsMember({"modia", "always-go"}))->capture_default_str();
  auto* at = cmd->add_option("--at", a->at, "Comma-separated times in seconds, e.g. 0,6.3,12 (the first step at or after each)");
  auto* every = cmd->add_option("--every", a->every, "Snapshot every DT seconds from t = 0")->check(positive_number());
  at->excludes(every);
  auto* video = cmd->add_option("--video", a->video,
                                "Also write the whole episode as an MP4 (H.264 if libx264 is there, else MPEG-4 "
                                "Part 2), one frame per step with the same overlays; --at/--every then optional");
  cmd->add_option("--speed", a->speed, "With --video: playback speed (1 = real time, 2 = twice as fast)")
      ->check(CLI::Range(0.1, 8.0))->capture_default_str();
  cmd->add_option("--view", a->view, "Camera: topdown or chase")->check(CLI::IsMember({"topdown", "chase"}))->capture_default_str();
  cmd->add_option("--size", a->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--overlays", a->overlays,
                  "Comma-separated subset of rays,route,dcs (default none). dcs: one badge line per "
                  "decision component that matters (the deciding one, rivals perceived or within "
                  "35 m), e.g. '13 stop  rv=at .62 blk=yes .81 los=no .55'");
  cmd->add_option("--extent", a->extent,
                  "Top-down view: metres from the junction to the nearer image edge (the frame "
                  "shifts only to keep the ego in view)")
      ->check(CLI::Range(2.0, 1000.0))->capture_default_str();
  cmd->add_option("--max-badges", a->max_badges,
                  "With --overlays dcs: at most this many DC badges (the deciding DC always shown)")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder (created) for the snapshots and contact_sheet.png");
  cmd->callback([a, at, every, video] {
    if (at->count() == 0 && every->count() == 0 && video->count() == 0)
      throw CLI::RequiredError("--at, --every or --video");
    if ((at->count() || every->count()) && a->out.empty()) throw CLI::RequiredError("--out");
    render::FrameOptions o;
    o.view = render::parse_view(a->view);
    std::tie(o.width, o.height) = parse_size(a->size);
    o.overlays = render::parse_overlays(a->overlays);
    o.extent = a->extent;
    o.max_badges = a->max_badges;
    const std::vector<double> times = at->count() ? parse_times(a->at) : std::vector<double>{};
    const auto scenario = worlds::load_world(a->world);
    const auto env = agents::select_environment(scenario, a->env);
    const auto pomdp = a->model.empty() ? planner::make_stop_uncontrolled(planner::StopUncontrolledParams{})
                                        : planner::load_model_pomdp(a->model);
    const auto policy = planner::solve_qmdp(pomdp);
    // A folder this run creates is removed again if the run fails (issue 10:
    // `--at 1000` left an empty one).
    std::error_code ec;
    // --video alone writes no folder (a->out empty).
    const bool existed = a->out.empty() || std::filesystem::exists(a->out, ec);
    if (!a->out.empty()) std::filesystem::create_directories(a->out);
    struct RemoveIfFailed {
      std::filesystem::path dir;
      bool armed;
      ~RemoveIfFailed() {
        std::error_code ignored;
        if (armed) std::filesystem::remove_all(dir, ignored);
      }
    } cleanup{a->out, !existed};
    const std::string model_name = a->model.empty() ? "prior" : std::filesystem::path(a->model).filename().string();
    o.header = a->env + "   seed " + std::to_string(a->seed) + "   model " + model_name + "   policy " + a->policy;
    experiment::FrameCapture capture(times, a->every, o, a->out);
    agents::EpisodeOptions eo;
    eo.policy = agents::parse_ego_policy(a->policy);
    // Rays also mark the hidden road points (FrameOptions::hidden_region).
    eo.record_rays = o.overlays.rays || o.hidden_region;
    std::unique_ptr<render::VideoWriter> writer;
    if (!a->video.empty()) {
      render::VideoOptions vo;
      // Frames per second = speed / dt, as a rational in milli-units (dt = 0.05 s, speed 1: 20 fps).
      vo.fps_num = static_cast<int>(std::lround(a->speed * 1000));
      vo.fps_den = static_cast<int>(std::lround(scenario.episode.dt_s * 1000));
      if (const auto parent = std::filesystem::path(a->video).parent_path(); !parent.empty())
        std::filesystem::create_directories(parent);
      writer = std::make_unique<render::VideoWriter>(a->video, o.width, o.height, vo);
      capture.set_video(writer.get());
    }
    // The episode is deterministic: a first run without pictures tells how
    // it ends, so the last frame (and the video's) can say so in its header.
    const auto ending = agents::run_episode(scenario, env, a->seed, pomdp, policy, eo);
    capture.set_end(scenario.episode.dt_s, static_cast<int>(ending.trace.size()) - 1,
                    experiment::episode_outcome_text(ending));
    const auto result = agents::run_episode(scenario, env, a->seed, pomdp, policy, eo, &capture);
    if (result.trace.size() != ending.trace.size() || result.outcome != ending.outcome)
      throw std::logic_error("render: the episode ran differently with an observer (not deterministic)");
    if (writer) {
      writer->finish();
      std::cout << a->video << "\n";
      std::cerr << "efsim: " << a->video << ": " << writer->frames() << " frames (" << writer->codec_name()
                << ")\n";
    }
    for (const auto& p : capture.written()) std::cout << p.string() << "\n";
    for (double t : capture.missed())
      std::cerr << "efsim: warning: the episode ended (" << agents::outcome_name(result.outcome)
                << " at " << result.metrics.total_time << " s) before t = " << t << " s\n";
    if (capture.frames().empty()) {
      if (writer) return;  // only the video was asked for
      throw std::runtime_error("render: no frame was captured");
    }
    render::ContactSheetOptions cs;
    cs.header = o.header + "   " + experiment::episode_outcome_text(result);
    const auto sheet = render::contact_sheet(capture.frames(), capture.captions(), cs);
    render::write_png(std::filesystem::path(a->out) / "contact_sheet.png", sheet);
    std::cout << (std::filesystem::path(a->out) / "contact_sheet.png").string() << "\n";
    cleanup.armed = false;
  });
}

// --los / --aggr defaults from an environment name VIS-DENSITY-BEHAVIOR
// (e.g. "no-low-normal": line of sight no, rival normal); the prior model's
// and an unparsable name's: no / normal.
std::pair<std::string, std::string> los_aggr_of_env(const std::string& env) {
  const auto a = env.find('-'), b = env.rfind('-');
  if (a == std::string::npos || b == a) return {"no", "normal"};
  const std::string vis = env.substr(0, a), beh = env.substr(b + 1);
  return {vis == "yes" ? "yes" : "no",
          beh == "cautious" || beh == "aggressive" ? beh : std::string("normal")};
}

void add_policy_map(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "policy-map",
      "Draw the QMDP policy over beliefs with the ego at the stop sign (paper Fig. 4), one panel per "
      "model side by side with a shared legend: x = rival position (before, at, inside, after; mixed "
      "between neighbours), y = P(blocking) 0..1. Writes DIR/policy_map.{png,svg,pdf} (--format) and "
      "DIR/policy_map.csv (the first panel's cells; policy_map_2.csv ... for the others).");
  struct Args {
    bool prior = false;
    std::vector<std::string> models, labels;
    std::string aggr, los, out, format = "png,svg,pdf";
    int resolution = 120;
  };
  auto a = std::make_shared<Args>();
  auto* prior = cmd->add_flag("--prior", a->prior, "A panel of the prior stop-uncontrolled model (SPEC defaults), first");
  auto* model = cmd->add_option("--model", a->models, "Model file (JSON) from efsim learn / filter; repeat for more panels")
                    ->check(CLI::ExistingFile);
  cmd->add_option("--label", a->labels, "Panel titles, one per panel in order (default: prior / the file names)");
  cmd->add_option("--aggr", a->aggr,
                  "Rival aggressiveness held fixed (default: each model's environment; prior: normal)")
      ->check(CLI::IsMember({"cautious", "normal", "aggressive"}));
  cmd->add_option("--los", a->los, "Clear line of sight held fixed (default: each model's environment; prior: no)")
      ->check(CLI::IsMember({"yes", "no"}));
  cmd->add_option("--resolution", a->resolution, "Grid cells per axis of the CSV")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->add_option("--format", a->format, "Comma-separated subset of png,svg,pdf")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder (created)")->required();
  cmd->callback([a, prior, model] {
    if (prior->count() == 0 && model->count() == 0) throw CLI::RequiredError("--prior or --model");
    const auto formats = render::parse_formats(a->format);
    struct Source {
      std::string label, env;
      planner::Pomdp pomdp;
    };
    std::vector<Source> sources;
    if (a->prior) sources.push_back({"prior", "", planner::make_stop_uncontrolled(planner::StopUncontrolledParams{})});
    for (const auto& m : a->models) {
      const auto file = planner::load_model(m);
      sources.push_back({std::filesystem::path(m).filename().string(), file.env, planner::load_model_pomdp(m)});
    }
    if (!a->labels.empty() && a->labels.size() != sources.size())
      throw std::invalid_argument("--label: " + std::to_string(a->labels.size()) + " labels for " +
                                  std::to_string(sources.size()) + " panels");
    std::vector<render::PolicyPanel> panels;
    const std::filesystem::path out(a->out);
    for (std::size_t k = 0; k < sources.size(); ++k) {
      auto [los, aggr] = los_aggr_of_env(sources[k].env);
      if (!a->los.empty()) los = a->los;
      if (!a->aggr.empty()) aggr = a->aggr;
      render::PolicyMapOptions o;
      o.aggressiveness = parse_aggr(aggr);
      o.clear_line_of_sight = los == "yes";
      o.resolution = a->resolution;
      render::PolicyPanel panel{a->labels.empty() ? sources[k].label + ": los " + los + ", rival " + aggr : a->labels[k],
                                planner::solve_qmdp(sources[k].pomdp), o};
      const auto map = render::compute_policy_map(panel.policy, o);
      const std::string csv = k == 0 ? "policy_map.csv" : "policy_map_" + std::to_string(k + 1) + ".csv";
      std::filesystem::create_directories(out);
      render::write_text_file(out / csv, render::policy_map_csv(map));
      int counts[3] = {0, 0, 0};
      for (const auto& c : map.cells) ++counts[c.action];
      const auto n = static_cast<double>(map.cells.size());
      std::printf("%s\n%s: stop %.1f%%  edge %.1f%%  go %.1f%%\n", (out / csv).c_str(), panel.label.c_str(),
                  100 * counts[0] / n, 100 * counts[1] / n, 100 * counts[2] / n);
      panels.push_back(std::move(panel));
    }
    for (const auto& p : render::write_policy_figure(panels, out, "policy_map", formats)) std::printf("%s\n", p.c_str());
  });
}

void add_plot(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plot", "Plot episodes written by 'efsim run' (paper Fig. 2): DIR/profiles.{png,svg,pdf} overlays every "
              "--episode (speed, ego position and visibility over a shared time axis, events marked: "
              "stop-sign hold, crossing the line, goal); with one episode also the four single SVG "
              "profiles and the action timeline.");
  struct Args {
    std::vector<std::string> episodes, labels;
    std::string out, format = "png,svg,pdf";
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--episode", a->episodes, "Episode folder holding trace.csv (and episode.json); repeat to overlay (at most 6)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--label", a->labels, "Legend text per --episode, in order (default: the folder names)");
  cmd->add_option("--format", a->format, "Comma-separated subset of png,svg,pdf for profiles.*")->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder (created)")->required();
  cmd->callback([a] {
    const auto formats = render::parse_formats(a->format);
    if (!a->labels.empty() && a->labels.size() != a->episodes.size())
      throw std::invalid_argument("--label: " + std::to_string(a->labels.size()) + " labels for " +
                                  std::to_string(a->episodes.size()) + " episodes");
    std::vector<render::EpisodeCurve> curves;
    for (std::size_t k = 0; k < a->episodes.size(); ++k) {
      const std::filesystem::path dir(a->episodes[k]);
      render::EpisodeCurve c;
      c.label = a->labels.empty() ? dir.filename().string() : a->labels[k];
      if (c.label.empty()) c.label = dir.parent_path().filename().string();
      c.trace = render::read_trace_csv(dir / "trace.csv");
      if (std::ifstream in(dir / "episode.json"); in) {
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        c.goal_reached = text.find("\"outcome\":\"goal\"") != std::string::npos ||
                         text.find("\"outcome\": \"goal\"") != std::string::npos;
      }
      curves.push_back(std::move(c));
    }
    if (a->episodes.size() == 1)
      for (const auto& p : render::write_episode_plots(a->episodes[0], a->out)) std::cout << p.string() << "\n";
    for (const auto& p : render::write_episode_figure(curves, a->out, "profiles", formats))
      std::cout << p.string() << "\n";
  });
}

}  // namespace

void register_render_commands(CLI::App& app) {
  add_render(app);
  add_policy_map(app);
  add_plot(app);
}

}  // namespace efsim::cli
