// efsim subcommands of the "render" group (see commands.h): render (episode
// snapshots), policy-map (paper Fig. 4), plot (paper Fig. 2b-d profiles).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "agents/episode.h"
#include "planner/model_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "render/episode_plots.h"
#include "render/image.h"
#include "render/policy_map.h"
#include "render/scene_renderer.h"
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
    std::string world, env, model, at, view = "topdown", size = "1280x720", overlays, out;
    std::uint64_t seed = 0;
    double every = 0;
    double extent = render::FrameOptions{}.extent;
    int max_badges = render::FrameOptions{}.max_badges;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--world", a->world, "World file (XML), e.g. worlds/t_intersection.xml")->required()->check(CLI::ExistingFile);
  cmd->add_option("--env", a->env, "Environment VIS-DENSITY-BEHAVIOR, e.g. no-low-normal")->required();
  cmd->add_option("--seed", a->seed, "Scenario seed")->required()->check(seed_number());
  cmd->add_option("--model", a->model, "Model file (JSON) for MODIA; default: the prior model");
  auto* at = cmd->add_option("--at", a->at, "Comma-separated times in seconds, e.g. 0,6.3,12 (the first step at or after each)");
  auto* every = cmd->add_option("--every", a->every, "Snapshot every DT seconds from t = 0")->check(positive_number());
  at->excludes(every);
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
  cmd->add_option("--out", a->out, "Output folder (created)")->required();
  cmd->callback([a, at, every] {
    if (at->count() == 0 && every->count() == 0)
      throw CLI::RequiredError("--at or --every");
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
    const bool existed = std::filesystem::exists(a->out, ec);
    std::filesystem::create_directories(a->out);
    struct RemoveIfFailed {
      std::filesystem::path dir;
      bool armed;
      ~RemoveIfFailed() {
        std::error_code ignored;
        if (armed) std::filesystem::remove_all(dir, ignored);
      }
    } cleanup{a->out, !existed};
    experiment::FrameCapture capture(times, a->every, o, a->out);
    agents::EpisodeOptions eo;
    eo.record_rays = o.overlays.rays;
    const auto result = agents::run_episode(scenario, env, a->seed, pomdp, policy, eo, &capture);
    for (const auto& p : capture.written()) std::cout << p.string() << "\n";
    for (double t : capture.missed())
      std::cerr << "efsim: warning: the episode ended (" << agents::outcome_name(result.outcome)
                << " at " << result.metrics.total_time << " s) before t = " << t << " s\n";
    if (capture.frames().empty()) throw std::runtime_error("render: no frame was captured");
    const auto sheet = render::contact_sheet(capture.frames(), capture.captions());
    render::write_png(std::filesystem::path(a->out) / "contact_sheet.png", sheet);
    std::cout << (std::filesystem::path(a->out) / "contact_sheet.png").string() << "\n";
    cleanup.armed = false;
  });
}

void add_policy_map(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "policy-map",
      "Draw the QMDP policy over beliefs with the ego at the stop sign (paper Fig. 4): "
      "x = rival position 1..4 (before, at, inside, after; mixed between neighbours), "
      "y = blocking 1..2 (1 = yes at the bottom, 2 = no at the top). Writes "
      "DIR/policy_map.png and DIR/policy_map.csv.");
  struct Args {
    bool prior = false;
    std::string model, aggr = "normal", los = "no", out;
    int resolution = 120;
  };
  auto a = std::make_shared<Args>();
  auto* prior = cmd->add_flag("--prior", a->prior, "Use the prior stop-uncontrolled model (SPEC defaults)");
  auto* model = cmd->add_option("--model", a->model, "Model file (JSON) from efsim learn / filter")->check(CLI::ExistingFile);
  prior->excludes(model);
  cmd->add_option("--aggr", a->aggr, "Rival aggressiveness held fixed")
      ->check(CLI::IsMember({"cautious", "normal", "aggressive"}))->capture_default_str();
  cmd->add_option("--los", a->los, "Clear line of sight held fixed")->check(CLI::IsMember({"yes", "no"}))->capture_default_str();
  cmd->add_option("--resolution", a->resolution, "Grid cells per axis")->check(CLI::Range(2, 1000))->capture_default_str();
  cmd->add_option("--out", a->out, "Output folder (created)")->required();
  cmd->callback([a, prior, model] {
    if (prior->count() == 0 && model->count() == 0) throw CLI::RequiredError("--prior or --model");
    render::PolicyMapOptions o;
    o.aggressiveness = parse_aggr(a->aggr);
    o.clear_line_of_sight = a->los == "yes";
    o.resolution = a->resolution;
    const auto pomdp = a->prior ? planner::make_stop_uncontrolled(planner::StopUncontrolledParams{})
                                : planner::load_model_pomdp(a->model);
    if (!a->prior)
      o.title = "QMDP policy of " + std::filesystem::path(a->model).filename().string() +
                ": los " + a->los + ", rival " + a->aggr;
    const auto map = render::write_policy_map(pomdp, o, a->out);
    int counts[3] = {0, 0, 0};
    for (const auto& c : map.cells) ++counts[c.action];
    const auto n = static_cast<double>(map.cells.size());
    std::printf("%s\n%s\nstop %.1f%%  edge %.1f%%  go %.1f%%\n",
                (std::filesystem::path(a->out) / "policy_map.png").c_str(),
                (std::filesystem::path(a->out) / "policy_map.csv").c_str(), 100 * counts[0] / n,
                100 * counts[1] / n, 100 * counts[2] / n);
  });
}

void add_plot(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plot", "Plot an episode written by 'efsim run' (paper Fig. 2b-d): speed, time (ego "
              "position) and visibility profiles and the action timeline, as SVG files.");
  struct Args {
    std::string episode, out;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--episode", a->episode, "Episode folder holding trace.csv (and episode.json)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--out", a->out, "Output folder (created)")->required();
  cmd->callback([a] {
    for (const auto& p : render::write_episode_plots(a->episode, a->out)) std::cout << p.string() << "\n";
  });
}

}  // namespace

void register_render_commands(CLI::App& app) {
  add_render(app);
  add_policy_map(app);
  add_plot(app);
}

}  // namespace efsim::cli
