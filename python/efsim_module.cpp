// efsim._efsim: the pybind11 binding of the efsim libraries. Thin on purpose:
// every function forwards to one library call and converts types (NumPy
// arrays for vectors and traces, dicts for small records). The Gymnasium-shaped
// Env is plain Python over Stepper (python/efsim/env.py). C++ exceptions keep
// their messages: std::invalid_argument -> ValueError, others -> RuntimeError.
// Long calls (episodes, QMDP, the filter, rendering) release the GIL.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/episode.h"
#include "agents/episode_io.h"
#include "agents/episode_stepper.h"
#include "planner/belief.h"
#include "planner/experience_filter.h"
#include "planner/history_io.h"
#include "planner/model_file.h"
#include "planner/modia.h"
#include "planner/pomdp_file.h"
#include "planner/qmdp.h"
#include "planner/stop_uncontrolled.h"
#include "planner/transition_counts.h"
#include "render/scene_renderer.h"
#include "worlds/world_file.h"

namespace py = pybind11;
using namespace efsim;

namespace {

using Doubles = py::array_t<double>;

Doubles to_numpy(const std::vector<double>& v) {
  Doubles a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<double> from_numpy(const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 1) throw std::invalid_argument("belief: want a 1-d array, got " + std::to_string(a.ndim()) + " dimensions");
  return {a.data(), a.data() + a.size()};
}

planner::Action to_action(int a) {
  if (a < 0 || a > 2) throw std::invalid_argument("action: want 0 (stop), 1 (edge) or 2 (go), got " + std::to_string(a));
  return static_cast<planner::Action>(a);
}

// A planner model with its QMDP policy solved once (what an episode needs).
struct Model {
  planner::Pomdp pomdp;
  planner::QmdpPolicy policy;
  std::string label;  // "prior" or the file it came from (episode.json's "model")
};

std::shared_ptr<Model> make_model(planner::Pomdp pomdp, std::string label) {
  auto m = std::make_shared<Model>();
  m->pomdp = std::move(pomdp);
  m->policy = planner::solve_qmdp(m->pomdp);
  m->label = std::move(label);
  return m;
}

// The scenario plus the path it was loaded from (episode.json's "world").
struct World {
  agents::Scenario scenario;
  std::string path;
};

py::dict decision_dict(const planner::ModiaDecision& d) {
  py::list dcs;
  for (const auto& dc : d.dcs) {
    py::dict x;
    x["rival_id"] = dc.rival_id;
    x["created"] = dc.created;
    x["observed"] = dc.observed;
    x["observation"] = dc.observation;
    x["fallback"] = dc.fallback;
    x["values"] = to_numpy(dc.values);
    x["wanted"] = static_cast<int>(dc.wanted);
    dcs.append(x);
  }
  py::dict out;
  out["action"] = static_cast<int>(d.action);
  out["reason"] = planner::reason_name(d.reason);
  out["deciding_rival"] = d.deciding_rival;
  out["planned"] = static_cast<int>(d.planned);
  out["dcs"] = dcs;
  out["dropped"] = d.dropped;
  return out;
}

py::dict components_dict(const std::map<int, planner::Modia::Component>& c) {
  py::dict out;
  for (const auto& [id, comp] : c) {
    py::dict x;
    x["belief"] = to_numpy(comp.belief);
    x["last_seen_t"] = comp.last_seen_t;
    out[py::int_(id)] = x;
  }
  return out;
}

// The percept as the Env's observation: what the ego perceives, nothing true.
py::dict percept_dict(const agents::Percept& p) {
  const auto n = static_cast<py::ssize_t>(p.rivals.size());
  py::array_t<std::int64_t> tuples({n, py::ssize_t{7}});
  py::array_t<double> measured({n, py::ssize_t{3}});
  auto t = tuples.mutable_unchecked<2>();
  auto m = measured.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& r = p.rivals[static_cast<std::size_t>(i)];
    t(i, 0) = r.id;
    t(i, 1) = static_cast<int>(r.tuple.ego);
    t(i, 2) = static_cast<int>(r.tuple.rival);
    t(i, 3) = r.tuple.blocking;
    t(i, 4) = static_cast<int>(r.tuple.aggressiveness);
    t(i, 5) = r.tuple.clear_line_of_sight;
    t(i, 6) = r.observation;
    m(i, 0) = r.measured_position.x;
    m(i, 1) = r.measured_position.y;
    m(i, 2) = r.measured_speed;
  }
  py::dict out;
  out["visibility"] = p.visibility;
  out["clear_line_of_sight"] = p.clear_line_of_sight;
  out["ego_position"] = static_cast<int>(p.ego_position);
  out["rivals"] = tuples;
  out["rivals_measured"] = measured;
  return out;
}

py::dict metrics_dict(const agents::EpisodeMetrics& m) {
  py::dict out;
  out["min_distance"] = m.min_distance;
  out["collision_risk"] = m.collision_risk;
  out["discomfort"] = m.discomfort;
  out["time_taken"] = m.time_taken;
  out["total_time"] = m.total_time;
  out["collisions"] = m.collisions;
  out["min_ttc"] = m.min_ttc;
  out["min_pet"] = m.min_pet;
  out["conflict_rivals"] = m.conflict_rivals;
  return out;
}

py::dict trace_dict(const std::vector<agents::TraceRow>& rows) {
  const auto n = static_cast<py::ssize_t>(rows.size());
  const auto col = [&](auto get) {
    using T = decltype(get(rows[0]));
    py::array_t<T> a(n);
    T* p = a.mutable_data();
    for (const auto& r : rows) *p++ = get(r);
    return a;
  };
  py::dict out;
  if (rows.empty()) return out;
  out["t"] = col([](const agents::TraceRow& r) { return r.t; });
  out["x"] = col([](const agents::TraceRow& r) { return r.x; });
  out["y"] = col([](const agents::TraceRow& r) { return r.y; });
  out["yaw"] = col([](const agents::TraceRow& r) { return r.yaw; });
  out["speed"] = col([](const agents::TraceRow& r) { return r.speed; });
  out["accel"] = col([](const agents::TraceRow& r) { return r.accel; });
  out["ego_pos"] = col([](const agents::TraceRow& r) { return static_cast<std::int64_t>(r.ego_pos); });
  out["action"] = col([](const agents::TraceRow& r) { return static_cast<std::int64_t>(r.action); });
  out["visibility"] = col([](const agents::TraceRow& r) { return r.visibility; });
  out["num_dcs"] = col([](const agents::TraceRow& r) { return static_cast<std::int64_t>(r.num_dcs); });
  out["nearest_rival_distance"] = col([](const agents::TraceRow& r) { return r.nearest_rival_distance; });
  return out;
}

// One episode's outputs as Python sees them; the C++ result is kept for
// trace_csv/episode_json/learning.
struct Episode {
  agents::EpisodeResult result;
  std::string world, model;
  agents::EgoPolicy policy;
};

render::Image render_snapshot(const sim::StaticScene& scene, const sim::Snapshot& snap, int width, int height,
                              const std::string& view, double extent) {
  render::FrameOptions o;
  o.view = render::parse_view(view);
  o.width = width;
  o.height = height;
  o.extent = extent;
  render::SceneRenderer r(width, height);
  return r.render(scene, snap, o);
}

py::array_t<std::uint8_t> image_array(const render::Image& img) {
  py::array_t<std::uint8_t> a({py::ssize_t{img.height}, py::ssize_t{img.width}, py::ssize_t{4}});
  std::copy(img.rgba.begin(), img.rgba.end(), a.mutable_data());
  return a;
}

// The stepper with what it refers to kept alive (world and model are shared).
struct Stepper {
  std::shared_ptr<const World> world;
  std::shared_ptr<const Model> model;
  agents::EnvSelection env;
  agents::EgoPolicy policy;
  std::unique_ptr<agents::EpisodeStepper> s;
};

}  // namespace

PYBIND11_MODULE(_efsim, m) {
  m.doc() = "efsim: the T-intersection simulator, MODIA planner and Experience Filter (C++ binding)";
  m.attr("ACTIONS") = std::vector<std::string>{"stop", "edge", "go"};
  m.attr("POSITIONS") = std::vector<std::string>{"before", "at", "inside", "after"};
  m.attr("AGGRESSIVENESS") = std::vector<std::string>{"cautious", "normal", "aggressive"};

  // --- Planner ---------------------------------------------------------------
  py::class_<planner::Pomdp>(m, "Pomdp", "A sparse tabular POMDP (T[a][s][s'], Z[a][s'][o], R[s][a]).")
      .def_property_readonly("num_states", &planner::Pomdp::num_states)
      .def_property_readonly("num_actions", &planner::Pomdp::num_actions)
      .def_property_readonly("num_observations", &planner::Pomdp::num_observations)
      .def_readonly("state_names", &planner::Pomdp::state_names)
      .def_readonly("action_names", &planner::Pomdp::action_names)
      .def_readonly("observation_names", &planner::Pomdp::observation_names)
      .def_readonly("discount", &planner::Pomdp::discount)
      .def("reward", &planner::Pomdp::reward, py::arg("state"), py::arg("action"))
      .def("to_text", &planner::pomdp_to_text, "The model in Cassandra's .pomdp format.")
      .def("save", [](const planner::Pomdp& p, const std::string& path) { planner::write_pomdp_file(path, p); },
           py::arg("path"), "Writes a .pomdp file (atomically).");
  m.def("stop_uncontrolled", [](const std::string& params_json) {
        return planner::make_stop_uncontrolled(params_json.empty() ? planner::StopUncontrolledParams{}
                                                                   : planner::load_params_file(params_json));
      }, py::arg("params_file") = "", "The paper's stop-uncontrolled prior POMDP (params from a JSON file if given).");
  m.def("load_pomdp", [](const std::string& path) { return planner::read_pomdp_file(path); }, py::arg("path"),
        "Reads a Cassandra .pomdp file.");
  m.def("parse_pomdp", [](const std::string& text, const std::string& source) { return planner::parse_pomdp(text, source); },
        py::arg("text"), py::arg("source_name") = "<string>");

  py::class_<planner::QmdpPolicy>(m, "QmdpPolicy", "QMDP alpha vectors (one per action).")
      .def_property_readonly("alpha", [](const planner::QmdpPolicy& p) {
        const auto na = static_cast<py::ssize_t>(p.alpha.size());
        const auto ns = na ? static_cast<py::ssize_t>(p.alpha[0].size()) : 0;
        py::array_t<double> a({na, ns});
        for (py::ssize_t i = 0; i < na; ++i)
          std::copy(p.alpha[i].begin(), p.alpha[i].end(), a.mutable_data(i, 0));
        return a;
      })
      .def_readonly("iterations", &planner::QmdpPolicy::iterations)
      .def_readonly("residual", &planner::QmdpPolicy::residual)
      .def("values", [](const planner::QmdpPolicy& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& b) {
        return to_numpy(p.values(from_numpy(b)));
      }, py::arg("belief"))
      .def("action", [](const planner::QmdpPolicy& p, const py::array_t<double, py::array::c_style | py::array::forcecast>& b) {
        return p.action(from_numpy(b));
      }, py::arg("belief"));
  m.def("solve_qmdp", &planner::solve_qmdp, py::arg("model"), py::arg("tolerance") = 1e-4,
        py::arg("max_iterations") = 100000, py::call_guard<py::gil_scoped_release>());

  py::class_<planner::BeliefUpdater>(m, "BeliefUpdater", "Bayes filter over a POMDP (keeps the model alive).")
      .def(py::init<const planner::Pomdp&>(), py::arg("model"), py::keep_alive<1, 2>())
      .def("update", [](const planner::BeliefUpdater& u, const py::array_t<double, py::array::c_style | py::array::forcecast>& b,
                        int action, int observation) {
        const auto belief = from_numpy(b);
        std::vector<double> out(belief.size());
        const auto r = u.update(belief, action, observation, out);
        return py::make_tuple(to_numpy(out), r.fallback);
      }, py::arg("belief"), py::arg("action"), py::arg("observation"),
         "b' ∝ Z(o|s',a) Σ_s T(s'|s,a) b(s); returns (b', fallback) where fallback means a zero normalizer.")
      .def("predict", [](const planner::BeliefUpdater& u, const py::array_t<double, py::array::c_style | py::array::forcecast>& b,
                         int action) {
        const auto belief = from_numpy(b);
        std::vector<double> out(belief.size());
        u.predict(belief, action, out);
        return to_numpy(out);
      }, py::arg("belief"), py::arg("action"))
      .def_static("uniform", [](std::size_t n) { return to_numpy(planner::BeliefUpdater::uniform(n)); });

  py::class_<planner::Modia>(m, "Modia", "MODIA: one QMDP decision component per perceived rival, safest action wins.")
      .def(py::init([](const planner::Pomdp& model, const planner::QmdpPolicy& policy, double drop_after_unseen_s,
                       double stop_hold_s) {
             planner::ModiaConfig c;
             c.drop_after_unseen_s = drop_after_unseen_s;
             c.stop_hold_s = stop_hold_s;
             return std::make_unique<planner::Modia>(model, policy, c);
           }),
           py::arg("model"), py::arg("policy"), py::arg("drop_after_unseen_s") = planner::ModiaConfig{}.drop_after_unseen_s,
           py::arg("stop_hold_s") = planner::ModiaConfig{}.stop_hold_s, py::keep_alive<1, 2>(), py::keep_alive<1, 3>())
      .def("step", [](planner::Modia& mo, double t, int applied, const std::vector<std::pair<int, int>>& observed,
                      bool stop_released) {
        std::vector<planner::DcInput> in;
        for (const auto& [id, o] : observed) in.push_back({id, o});
        return decision_dict(mo.step(t, to_action(applied), in, stop_released));
      }, py::arg("t"), py::arg("applied"), py::arg("observed"), py::arg("stop_released"),
         "observed: [(rival_id, observation index)]; returns the decision with every DC's values.")
      .def_property_readonly("components", [](const planner::Modia& mo) { return components_dict(mo.components()); })
      .def("reset", &planner::Modia::reset);

  // Learning and the Experience Filter.
  py::class_<planner::EpisodeHistory>(m, "History", "One episode's (action, per-rival observations) steps.")
      .def_readonly("env", &planner::EpisodeHistory::env)
      .def_readonly("seed", &planner::EpisodeHistory::seed)
      .def_property_readonly("num_steps", [](const planner::EpisodeHistory& h) { return h.steps.size(); });
  m.def("read_histories", [](const std::string& path) { return planner::read_histories(path); }, py::arg("path"));
  m.def("write_histories", [](const std::string& path, const std::vector<planner::EpisodeHistory>& h) {
    planner::write_histories(path, h);
  }, py::arg("path"), py::arg("histories"));

  py::class_<planner::ModelFile>(m, "ModelFile", "A learned or filtered transition model (efsim's JSON model file).")
      .def_readonly("env", &planner::ModelFile::env)
      .def_property_readonly("kind", [](const planner::ModelFile& f) {
        return f.kind == planner::ModelFile::Kind::learned ? "learned" : "filtered";
      })
      .def_property_readonly("num_transitions", [](const planner::ModelFile& f) { return f.counts.size(); })
      .def("to_pomdp", &planner::to_pomdp)
      .def("to_json", &planner::model_to_json_text)
      .def("save", [](const planner::ModelFile& f, const std::string& path) { planner::save_model(path, f); }, py::arg("path"));
  m.def("load_model_file", &planner::load_model, py::arg("path"));
  m.def("learn", [](const std::string& env, const std::vector<planner::EpisodeHistory>& histories, double prior_count) {
        planner::TransitionCounts counts;
        planner::count_histories(counts, histories);
        return planner::ModelFile::learned(env, counts, prior_count);
      }, py::arg("env"), py::arg("histories"), py::arg("prior_count") = 2000.0,
      "Counts the histories' transitions into a learned model of environment env.");
  m.def("experience_filter", [](const std::vector<planner::ModelFile>& sources, const std::string& target,
                                const std::string& method, double sigma, const std::vector<double>& lengthscales) {
        planner::FilterOptions o;
        o.method = planner::parse_filter_method(method);
        o.sigma = sigma;
        o.lengthscales = lengthscales;
        planner::FilterResult r;
        {
          py::gil_scoped_release nogil;
          r = planner::experience_filter(sources, target, o);
        }
        return py::make_tuple(to_numpy(r.weights), r.model);
      }, py::arg("sources"), py::arg("target_env"), py::arg("method") = "gaussian", py::arg("sigma") = 1.0,
      py::arg("lengthscales") = std::vector<double>{1.0},
      "The Experience Filter: (weights per source, the filtered model for target_env).");

  // --- Worlds, models, episodes ----------------------------------------------
  py::class_<World, std::shared_ptr<World>>(m, "World", "A loaded world file (the scenario and its environments).")
      .def_property_readonly("name", [](const World& w) { return w.scenario.name; })
      .def_readonly("path", &World::path)
      .def("environments", [](const World& w) { return agents::environment_names(w.scenario); })
      .def_property_readonly("dt", [](const World& w) { return w.scenario.episode.dt_s; })
      .def_property_readonly("max_time", [](const World& w) { return w.scenario.episode.max_time_s; });
  m.def("load_world", [](const std::string& path) {
    return std::make_shared<World>(World{worlds::load_world(path), path});
  }, py::arg("path"));

  py::class_<Model, std::shared_ptr<Model>>(m, "Model", "A POMDP with its QMDP policy solved (what an episode drives with).")
      .def_readonly("pomdp", &Model::pomdp)
      .def_readonly("policy", &Model::policy)
      .def_readonly("label", &Model::label);
  m.def("prior_model", [] {
    py::gil_scoped_release nogil;
    return make_model(planner::make_stop_uncontrolled(), "prior");
  }, "The prior stop-uncontrolled model with its QMDP policy (efsim run's default).");
  m.def("load_model", [](const std::string& path) {
    py::gil_scoped_release nogil;
    return make_model(planner::load_model_pomdp(path), path);
  }, py::arg("path"), "A learned/filtered JSON model file with its QMDP policy (efsim run --model).");
  m.def("model_from_pomdp", [](const planner::Pomdp& p, const std::string& label) { return make_model(p, label); },
        py::arg("pomdp"), py::arg("label") = "custom");

  py::class_<Episode>(m, "Episode", "One episode's outcome, metrics, per-step trace and history.")
      .def_property_readonly("env", [](const Episode& e) { return e.result.env; })
      .def_property_readonly("seed", [](const Episode& e) { return e.result.seed; })
      .def_property_readonly("outcome", [](const Episode& e) { return agents::outcome_name(e.result.outcome); })
      .def_property_readonly("metrics", [](const Episode& e) { return metrics_dict(e.result.metrics); })
      .def_property_readonly("trace", [](const Episode& e) { return trace_dict(e.result.trace); },
                             "Columns of trace.csv as NumPy arrays (ego_pos/action as integer codes).")
      .def_property_readonly("history", [](const Episode& e) { return e.result.history; })
      .def("trace_csv", [](const Episode& e) { return agents::trace_csv(e.result); }, "trace.csv, as efsim run writes it.")
      .def("episode_json", [](const Episode& e) { return agents::episode_json(e.result, e.world, e.model, e.policy); },
           "episode.json, as efsim run writes it.");

  m.def("_run_episode", [](const std::shared_ptr<World>& w, const std::string& env, std::uint64_t seed,
                           const std::shared_ptr<Model>& model, const std::string& policy) {
    const auto sel = agents::select_environment(w->scenario, env);
    agents::EpisodeOptions o;
    o.policy = agents::parse_ego_policy(policy);
    Episode e;
    {
      py::gil_scoped_release nogil;
      e.result = agents::run_episode(w->scenario, sel, seed, model->pomdp, model->policy, o);
    }
    e.world = w->path;
    e.model = model->label;
    e.policy = o.policy;
    return e;
  });

  py::class_<Stepper>(m, "Stepper", "One episode step by step: observe(), decide(), advance(action) (agents::EpisodeStepper).")
      .def(py::init([](const std::shared_ptr<World>& w, const std::string& env, std::uint64_t seed,
                       const std::shared_ptr<Model>& model, const std::string& policy, bool record_rays) {
             auto st = std::make_unique<Stepper>();
             st->world = w;
             st->model = model;
             st->env = agents::select_environment(w->scenario, env);
             st->policy = agents::parse_ego_policy(policy);
             agents::EpisodeOptions o;
             o.policy = st->policy;
             o.record_rays = record_rays;
             st->s = std::make_unique<agents::EpisodeStepper>(w->scenario, st->env, seed, model->pomdp, model->policy, o);
             return st;
           }),
           py::arg("world"), py::arg("env"), py::arg("seed"), py::arg("model"), py::arg("policy") = "modia",
           py::arg("record_rays") = false)
      .def_property_readonly("done", [](const Stepper& s) { return s.s->done(); })
      .def_property_readonly("step_index", [](const Stepper& s) { return s.s->step_index(); })
      .def_property_readonly("time", [](const Stepper& s) { return s.s->time(); })
      .def_property_readonly("released", [](const Stepper& s) { return s.s->released(); })
      .def("observe", [](Stepper& s) { return percept_dict(s.s->observe()); })
      .def("last_observation", [](const Stepper& s) -> py::object {
        const auto* p = s.s->last_percept();
        return p ? py::object(percept_dict(*p)) : py::object(py::none());
      }, "The percept of the last observe() (None before the first).")
      .def("decide", [](Stepper& s) { return decision_dict(s.s->decide()); })
      .def("policy_action", [](Stepper& s) { return static_cast<int>(s.s->policy_action()); },
           "The action the built-in policy executes this step (decide()'s, or an exploration draw).")
      .def("advance", [](Stepper& s, int action) {
        const auto a = to_action(action);
        py::gil_scoped_release nogil;
        return static_cast<int>(s.s->advance(a));
      }, py::arg("action"))
      .def_property_readonly("components", [](const Stepper& s) { return components_dict(s.s->components()); })
      .def_property_readonly("ego", [](const Stepper& s) {
        const auto& e = s.s->ego_state();
        py::dict d;
        d["x"] = e.pose.p.x;
        d["y"] = e.pose.p.y;
        d["yaw"] = e.pose.yaw;
        d["speed"] = e.speed;
        return d;
      }, "The ego's true bicycle state (rear axle pose, speed): ground truth, not an observation.")
      .def_property_readonly("outcome", [](const Stepper& s) { return agents::outcome_name(s.s->result().outcome); })
      .def_property_readonly("metrics", [](const Stepper& s) { return metrics_dict(s.s->result().metrics); })
      .def_property_readonly("trace", [](const Stepper& s) { return trace_dict(s.s->result().trace); })
      .def("episode", [](const Stepper& s) {
        Episode e;
        e.result = s.s->result();
        e.world = s.world->path;
        e.model = s.model->label;
        e.policy = s.policy;
        return e;
      }, "The result so far as an Episode (final once done).")
      .def("render", [](const Stepper& s, int width, int height, const std::string& view, double extent) {
        const auto snap = s.s->snapshot();
        render::Image img;
        {
          py::gil_scoped_release nogil;
          img = render_snapshot(s.s->scene(), snap, width, height, view, extent);
        }
        return image_array(img);
      }, py::arg("width") = 640, py::arg("height") = 360, py::arg("view") = "topdown", py::arg("extent") = 32.0,
         "The current state as an RGBA image, shape (height, width, 4), uint8 (OSMesa, no display).");
}
