// Episode batches over MPI ranks (see mpi_episodes.h).
#include "tools/experiment/mpi_episodes.h"

#include <memory>
#include <sstream>
#include <stdexcept>

#include "planner/history_io.h"
#include "tools/experiment/trial_csv.h"
#include "tools/experiment/wire.h"

namespace efsim::experiment {
namespace {

void put_names(wire::Writer& w, const std::vector<std::string>& names) {
  w.u64(names.size());
  for (const auto& n : names) w.str(n);
}

std::vector<std::string> get_names(wire::Reader& r) {
  std::vector<std::string> out(r.count(8));
  for (auto& n : out) n = r.str();
  return out;
}

void put_rows(wire::Writer& w, const std::vector<planner::SparseRows>& m) {
  w.u64(m.size());
  for (const auto& rows : m) {
    w.u64(rows.row_start.size());
    for (auto s : rows.row_start) w.i64(s);
    w.u64(rows.entries.size());
    for (const auto& e : rows.entries) {
      w.i64(e.col);
      w.f64(e.p);
    }
  }
}

std::vector<planner::SparseRows> get_rows(wire::Reader& r) {
  std::vector<planner::SparseRows> m(r.count(16));
  for (auto& rows : m) {
    rows.row_start.resize(r.count(8));
    for (auto& s : rows.row_start) s = static_cast<std::int32_t>(r.i64());
    rows.entries.resize(r.count(16));
    for (auto& e : rows.entries) {
      e.col = static_cast<std::int32_t>(r.i64());
      e.p = r.f64();
    }
  }
  return m;
}

struct DecodedBatch {
  std::string env;
  std::vector<std::uint64_t> seeds;
  planner::Pomdp model;
  planner::AlphaPolicy policy;
  double exploration = 0;
  bool record_beliefs = false;
};

DecodedBatch decode_batch(const std::string& bytes) {
  wire::Reader r(bytes);
  DecodedBatch b;
  b.env = r.str();
  b.seeds.resize(r.count(8));
  for (auto& s : b.seeds) s = r.u64();
  b.exploration = r.f64();
  b.record_beliefs = r.u64() != 0;
  auto& p = b.model;
  p.state_names = get_names(r);
  p.action_names = get_names(r);
  p.observation_names = get_names(r);
  p.discount = r.f64();
  p.T = get_rows(r);
  p.Z = get_rows(r);
  p.R = r.f64s();
  p.start = r.f64s();
  b.policy.alpha.resize(r.count(8));
  for (auto& a : b.policy.alpha) a = r.f64s();
  b.policy.vector_action.resize(r.count(8));
  for (auto& k : b.policy.vector_action) k = static_cast<int>(r.i64());
  b.policy.action_count = static_cast<std::size_t>(r.u64());
  if (!r.done()) throw std::runtime_error("episode batch message: trailing bytes");
  return b;
}

}  // namespace

std::string encode_batch(const EpisodeBatch& b) {
  if (!b.model || !b.policy) throw std::invalid_argument("encode_batch: a batch needs its model and policy");
  wire::Writer w;
  w.str(b.env);
  w.u64(b.seeds.size());
  for (auto s : b.seeds) w.u64(s);
  w.f64(b.exploration);
  w.u64(b.record_beliefs ? 1 : 0);
  const auto& p = *b.model;
  put_names(w, p.state_names);
  put_names(w, p.action_names);
  put_names(w, p.observation_names);
  w.f64(p.discount);
  put_rows(w, p.T);
  put_rows(w, p.Z);
  w.f64s(p.R);
  w.f64s(p.start);
  w.u64(b.policy->alpha.size());
  for (const auto& a : b.policy->alpha) w.f64s(a);
  w.u64(b.policy->vector_action.size());
  for (int k : b.policy->vector_action) w.i64(k);
  w.u64(b.policy->action_count);
  return w.take();
}

std::string encode_run(const EpisodeRun& run) {
  wire::Writer w;
  // The metrics as the evaluation cache stores them (%.17g: exact).
  w.str(metrics_csv_fields(run.metrics));
  std::ostringstream hist;
  planner::write_histories(hist, std::span<const planner::EpisodeHistory>(&run.history, 1));
  w.str(hist.str());
  w.u64(run.beliefs.size());
  for (const auto& b : run.beliefs) w.f64s(b);
  return w.take();
}

EpisodeRun decode_run(const std::string& bytes) {
  wire::Reader r(bytes);
  EpisodeRun run;
  run.metrics = parse_metrics_fields(split_csv_line(r.str()), 0, "episode result message", 1);
  std::istringstream hist(r.str());
  auto h = planner::read_histories(hist, "episode result message");
  if (h.size() != 1) throw std::runtime_error("episode result message: expected one history, got " + std::to_string(h.size()));
  run.history = std::move(h.front());
  run.beliefs.resize(r.count(8));
  for (auto& b : run.beliefs) b = r.f64s();
  if (!r.done()) throw std::runtime_error("episode result message: trailing bytes");
  return run;
}

MpiPool::Handler episode_batch_handler(EpisodeFn episode) {
  return [episode](const std::string& payload) -> MpiPool::TaskFn {
    auto b = std::make_shared<const DecodedBatch>(decode_batch(payload));
    return [b, episode](std::size_t i) {
      if (i >= b->seeds.size()) throw std::out_of_range("episode batch: task " + std::to_string(i) + " of " + std::to_string(b->seeds.size()));
      return encode_run(episode(b->env, b->seeds[i], b->model, b->policy, b->exploration, b->record_beliefs));
    };
  };
}

BatchRunner mpi_batch_runner(MpiPool& pool) {
  return [&pool](const EpisodeBatch& batch) {
    const auto results = pool.map(kEpisodeBatchKind, encode_batch(batch), batch.seeds.size());
    std::vector<EpisodeRun> runs;
    runs.reserve(results.size());
    for (const auto& r : results) runs.push_back(decode_run(r));
    return runs;
  };
}

}  // namespace efsim::experiment
