#include "tools/experiment/results.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "tools/experiment/files.h"
#include "tools/experiment/trial_csv.h"

namespace efsim::experiment {
namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

const char* const kMetrics[] = {"collision_risk", "discomfort", "time_taken"};

double norm_of(const TrialRow& r, int metric) {
  return metric == 0 ? r.collision_risk_norm : metric == 1 ? r.discomfort_norm : r.time_taken_norm;
}

std::string fmt(double x, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string pm(const MeanStd& m) { return fmt(m.mean) + " ± " + fmt(m.std); }

// Method order of the paper's table, then ours.
int method_rank(const std::string& m) {
  static const std::vector<std::string> order{kExperienceFilter, kExperienceFilterFitted, kExperienceFilterCounts, kEntireDataset,
                                              kNearestNeighbour, kExplicitTraining, kPrior};
  const auto it = std::find(order.begin(), order.end(), m);
  return static_cast<int>(it - order.begin());
}

std::string display(const std::string& m) {
  if (m == kExperienceFilter) return "Experience Filter";
  if (m == kExperienceFilterFitted) return "Experience Filter (fitted ℓ)";
  if (m == kExperienceFilterCounts) return "Experience Filter (coverage-aware)";
  if (m == kEntireDataset) return "Entire dataset";
  if (m == kNearestNeighbour) return "Nearest neighbour";
  if (m == kExplicitTraining) return "Explicit training";
  if (m == kPrior) return "Prior (no learning)";
  return m;
}

// The paper measured one holdout, no-low-normal: its figures belong to that
// holdout's cells only (issue 10: they were repeated for every holdout).
const PaperCell* paper_cell(const std::string& holdout, const std::string& method, int effort) {
  if (holdout != "no-low-normal") return nullptr;
  for (const auto& c : paper_table1())
    if (method == c.method && effort == c.effort) return &c;
  return nullptr;
}

// Paired differences a − b of a normalized metric over (holdout, seed) for
// efforts in [min_effort, max_effort]; the explicit method has effort 0 and
// pairs with every effort.
struct Index {
  std::map<std::tuple<std::string, std::string, int, std::uint64_t>, const TrialRow*> rows;
  explicit Index(const std::vector<TrialRow>& trials) {
    for (const auto& t : trials) rows[{t.holdout, t.method, t.effort, t.seed}] = &t;
  }
  const TrialRow* find(const std::string& h, const std::string& m, int e, std::uint64_t s) const {
    const auto it = rows.find({h, m, e, s});
    return it == rows.end() ? nullptr : it->second;
  }
};

ordered_json interval_json(const std::vector<double>& d, const ExperimentConfig& c, std::uint64_t salt) {
  ordered_json j;
  j["pairs"] = d.size();
  if (d.empty()) {
    j["verdict"] = "no data";
    return j;
  }
  const auto ms = mean_std(d);
  const auto ci = bootstrap_mean_ci(d, c.bootstrap_samples, c.bootstrap_seed + salt, c.confidence);
  j["mean_difference"] = ms.mean;
  j["ci"] = {ci.lo, ci.hi};
  j["verdict"] = lower_is_better_verdict(ci);
  return j;
}

}  // namespace

const std::vector<PaperCell>& paper_table1() {
  static const std::vector<PaperCell> t{
      {kExperienceFilter, 3, 0.8173, 0.1266, 0.7483, 0.0531, 0.7971, 0.0444},
      {kExperienceFilter, 6, 0.5640, 0.1581, 0.5936, 0.0411, 0.6783, 0.0179},
      {kExperienceFilter, 9, 0.5609, 0.1554, 0.4283, 0.0202, 0.5042, 0.0153},
      {kExperienceFilter, 12, 0.5132, 0.1369, 0.4305, 0.0206, 0.5137, 0.0125},
      {kExperienceFilter, 15, 0.4587, 0.1473, 0.4345, 0.0202, 0.5324, 0.0325},
      {kEntireDataset, 3, 0.7998, 0.1346, 0.8684, 0.0727, 0.9380, 0.0619},
      {kEntireDataset, 6, 0.7484, 0.1517, 0.9019, 0.0805, 0.9146, 0.0555},
      {kEntireDataset, 9, 0.8113, 0.1297, 0.9218, 0.0781, 0.9144, 0.0528},
      {kEntireDataset, 12, 0.6838, 0.1660, 0.8762, 0.0753, 0.9127, 0.0539},
      {kEntireDataset, 15, 0.8488, 0.1218, 0.9098, 0.0683, 0.9120, 0.0456},
      {kNearestNeighbour, 3, 0.7497, 0.1437, 0.8292, 0.0620, 0.8373, 0.0484},
      {kNearestNeighbour, 6, 0.4135, 0.1635, 0.5203, 0.0416, 0.6158, 0.0291},
      {kNearestNeighbour, 9, 0.5201, 0.1601, 0.5065, 0.0228, 0.5937, 0.0314},
      {kNearestNeighbour, 12, 0.5610, 0.1462, 0.5054, 0.0232, 0.6384, 0.0421},
      {kNearestNeighbour, 15, 0.5411, 0.1547, 0.4643, 0.0222, 0.5643, 0.0228},
      {kExplicitTraining, 0, 0.4345, 0.1644, 0.4343, 0.0153, 0.5061, 0.0124},
  };
  return t;
}

void normalize_trials(std::vector<TrialRow>& trials) {
  std::map<std::string, std::array<double, 3>> top;
  for (const auto& t : trials) {
    auto& m = top[t.holdout];
    m[0] = std::max(m[0], t.raw.collision_risk);
    m[1] = std::max(m[1], t.raw.discomfort);
    m[2] = std::max(m[2], t.raw.time_taken);
  }
  for (auto& t : trials) {
    const auto& m = top[t.holdout];
    t.collision_risk_norm = m[0] > 0 ? t.raw.collision_risk / m[0] : 0;
    t.discomfort_norm = m[1] > 0 ? t.raw.discomfort / m[1] : 0;
    t.time_taken_norm = m[2] > 0 ? t.raw.time_taken / m[2] : 0;
  }
}

std::vector<CellSummary> summarize_cells(const std::vector<TrialRow>& trials) {
  std::set<std::string> holdouts;
  for (const auto& t : trials) holdouts.insert(t.holdout);
  std::map<std::tuple<std::string, int, int, std::string>, std::vector<const TrialRow*>> groups;
  for (const auto& t : trials) {
    groups[{t.holdout, method_rank(t.method), t.effort, t.method}].push_back(&t);
    if (holdouts.size() > 1) groups[{"~all", method_rank(t.method), t.effort, t.method}].push_back(&t);
  }
  std::vector<CellSummary> out;
  for (const auto& [key, rows] : groups) {
    CellSummary c;
    c.holdout = std::get<0>(key) == "~all" ? "all" : std::get<0>(key);
    c.method = std::get<3>(key);
    c.effort = std::get<2>(key);
    c.n = rows.size();
    std::vector<double> v[3], ttc, pet;
    double total = 0;
    for (const auto* r : rows) {
      for (int m = 0; m < 3; ++m) v[m].push_back(norm_of(*r, m));
      ttc.push_back(r->raw.min_ttc);
      pet.push_back(r->raw.min_pet);
      c.goals += r->raw.outcome == "goal";
      c.deadlocks += r->raw.outcome == "deadlock";
      c.timeouts += r->raw.outcome == "timeout";
      c.collisions += r->raw.collisions > 0;
      total += r->raw.total_time;
    }
    c.collision_risk = mean_std(v[0]);
    c.discomfort = mean_std(v[1]);
    c.time_taken = mean_std(v[2]);
    c.mean_total_time = total / static_cast<double>(rows.size());
    c.min_ttc = mean_std(ttc);
    c.min_pet = mean_std(pet);
    out.push_back(c);
  }
  return out;
}

std::vector<fs::path> write_results(const ExperimentConfig& config, const std::vector<TrialRow>& trials,
                                    const fs::path& out, const std::vector<AgreementRow>& agreement) {
  std::vector<fs::path> files;
  const auto put = [&](const std::string& name, const std::string& text) {
    write_file_atomic(out / name, text);
    files.push_back(out / name);
  };

  // trials.csv
  {
    std::string t = "holdout,method,effort,seed," + metrics_csv_columns() +
                    ",collision_risk_norm,discomfort_norm,time_taken_norm\n";
    for (const auto& r : trials)
      t += r.holdout + "," + r.method + "," + std::to_string(r.effort) + "," + std::to_string(r.seed) + "," +
           metrics_csv_fields(r.raw) + "," + format_double(r.collision_risk_norm) + "," +
           format_double(r.discomfort_norm) + "," + format_double(r.time_taken_norm) + "\n";
    put("trials.csv", t);
  }

  const auto cells = summarize_cells(trials);
  // table1.csv
  {
    std::string t =
        "holdout,method,effort,n,collision_risk_mean,collision_risk_std,discomfort_mean,discomfort_std,"
        "time_taken_mean,time_taken_std,goals,collisions,deadlocks,timeouts,mean_total_time,"
        "paper_collision_risk_mean,paper_collision_risk_std,paper_discomfort_mean,paper_discomfort_std,"
        "paper_time_taken_mean,paper_time_taken_std,min_ttc_mean,min_ttc_std,min_pet_mean,min_pet_std\n";
    for (const auto& c : cells) {
      t += c.holdout + "," + c.method + "," + std::to_string(c.effort) + "," + std::to_string(c.n) + "," +
           format_double(c.collision_risk.mean) + "," + format_double(c.collision_risk.std) + "," +
           format_double(c.discomfort.mean) + "," + format_double(c.discomfort.std) + "," +
           format_double(c.time_taken.mean) + "," + format_double(c.time_taken.std) + "," +
           std::to_string(c.goals) + "," + std::to_string(c.collisions) + "," + std::to_string(c.deadlocks) +
           "," + std::to_string(c.timeouts) + "," + format_double(c.mean_total_time);
      const PaperCell* p = paper_cell(c.holdout, c.method, c.effort);
      if (p)
        t += "," + fmt(p->risk) + "," + fmt(p->risk_sd) + "," + fmt(p->discomfort) + "," + fmt(p->discomfort_sd) +
             "," + fmt(p->time) + "," + fmt(p->time_sd);
      else
        t += ",,,,,,";
      t += "," + format_double(c.min_ttc.mean) + "," + format_double(c.min_ttc.std) + "," +
           format_double(c.min_pet.mean) + "," + format_double(c.min_pet.std);
      t += "\n";
    }
    put("table1.csv", t);
  }

  // summary.json: the paper's claims per metric, paired over shared seeds.
  const Index index(trials);
  std::set<std::string> holdouts;
  std::set<std::uint64_t> seeds;
  for (const auto& t : trials) {
    holdouts.insert(t.holdout);
    seeds.insert(t.seed);
  }
  std::vector<int> efforts = config.efforts;
  std::sort(efforts.begin(), efforts.end());
  ordered_json summary;
  summary["efsim_version"] = EFSIM_VERSION;
  summary["holdouts"] = holdouts;
  summary["trials_per_cell"] = config.trials;
  summary["efforts"] = efforts;
  summary["confidence"] = config.confidence;
  summary["bootstrap_samples"] = config.bootstrap_samples;
  summary["note"] =
      "Differences are of normalized metrics (lower is better), paired over the shared trial seeds "
      "(and holdouts); 'holds' when the whole confidence interval of the mean difference favours the "
      "claim, 'does not hold' when it is wholly against it, 'undecided' when it contains 0.";
  ordered_json claims = ordered_json::array();
  std::uint64_t salt = 0;
  const auto compare = [&](const char* id, const char* title, const char* statement, const std::string& a,
                           const std::string& b, int min_effort) {
    ordered_json claim;
    claim["id"] = id;
    claim["title"] = title;
    claim["statement"] = statement;
    claim["min_effort"] = min_effort;
    for (int m = 0; m < 3; ++m) {
      std::vector<double> all;
      ordered_json per = ordered_json::array();
      for (int e : efforts) {
        if (e < min_effort) continue;
        std::vector<double> d;
        for (const auto& h : holdouts)
          for (auto s : seeds) {
            const auto* ra = index.find(h, a, e, s);
            const auto* rb = index.find(h, b, e, s);
            if (ra && rb) d.push_back(norm_of(*ra, m) - norm_of(*rb, m));
          }
        all.insert(all.end(), d.begin(), d.end());
        auto j = interval_json(d, config, ++salt);
        j["effort"] = e;
        per.push_back(j);
      }
      auto j = interval_json(all, config, ++salt);
      j["per_effort"] = per;
      claim["metrics"][kMetrics[m]] = j;
    }
    claims.push_back(claim);
  };
  compare("ef-beats-entire", "EF < Entire dataset (E ≥ 6)", "The Experience Filter beats Entire dataset once E >= 6", kExperienceFilter,
          kEntireDataset, 6);
  compare("ef-beats-nearest", "EF < Nearest neighbour (E ≥ 9)", "The Experience Filter beats Nearest neighbour once E >= 9", kExperienceFilter,
          kNearestNeighbour, 9);
  {
    ordered_json claim;
    claim["id"] = "ef-approaches-explicit";
    claim["title"] = "EF approaches Explicit as E grows (EF(E max) − EF(E min) < 0)";
    claim["statement"] =
        "The Experience Filter approaches Explicit training as E grows: the gap EF(E) - Explicit shrinks "
        "from the smallest to the largest E (verdict); the remaining gap at the largest E is reported";
    if (!efforts.empty()) {
      const int lo = efforts.front(), hi = efforts.back();
      claim["smallest_effort"] = lo;
      claim["largest_effort"] = hi;
      for (int m = 0; m < 3; ++m) {
        std::vector<double> shrink, final_gap;
        ordered_json gaps = ordered_json::array();
        for (int e : efforts) {
          std::vector<double> g;
          for (const auto& h : holdouts)
            for (auto s : seeds) {
              const auto* ef = index.find(h, kExperienceFilter, e, s);
              const auto* ex = index.find(h, kExplicitTraining, 0, s);
              if (ef && ex) g.push_back(norm_of(*ef, m) - norm_of(*ex, m));
            }
          auto j = interval_json(g, config, ++salt);
          j["effort"] = e;
          gaps.push_back(j);
        }
        for (const auto& h : holdouts)
          for (auto s : seeds) {
            const auto* a = index.find(h, kExperienceFilter, hi, s);
            const auto* b = index.find(h, kExperienceFilter, lo, s);
            const auto* ex = index.find(h, kExplicitTraining, 0, s);
            if (a && b) shrink.push_back(norm_of(*a, m) - norm_of(*b, m));
            if (a && ex) final_gap.push_back(norm_of(*a, m) - norm_of(*ex, m));
          }
        auto j = interval_json(shrink, config, ++salt);  // gap(hi) − gap(lo) = EF(hi) − EF(lo)
        j["gap_at_largest_effort"] = interval_json(final_gap, config, ++salt);
        j["gap_per_effort"] = gaps;
        claim["metrics"][kMetrics[m]] = j;
      }
    }
    claims.push_back(claim);
  }
  // Does learning help? Explicit training and the filter at the largest E
  // against the prior, on the raw safety metrics. The difference is how much
  // worse the method is than the prior (collisions: method − prior; TTC and
  // PET, where higher is safer: prior − method), so 'holds' = safer.
  {
    const auto raw_compare = [&](const char* id, const char* title, const std::string& a, int ea) {
      ordered_json claim;
      claim["id"] = id;
      claim["title"] = title;
      claim["statement"] = "difference = how much less safe the method is than the prior (collisions: method - prior; "
                           "min_ttc, min_pet: prior - method); 'holds' = the method is safer";
      const char* names[] = {"collisions", "min_ttc", "min_pet"};
      for (int m = 0; m < 3; ++m) {
        std::vector<double> d;
        for (const auto& h : holdouts)
          for (auto s : seeds) {
            const auto* ra = index.find(h, a, ea, s);
            const auto* rp = index.find(h, kPrior, 0, s);
            if (!ra || !rp) continue;
            if (m == 0) d.push_back((ra->raw.collisions > 0) - (rp->raw.collisions > 0));
            if (m == 1) d.push_back(rp->raw.min_ttc - ra->raw.min_ttc);
            if (m == 2) d.push_back(rp->raw.min_pet - ra->raw.min_pet);
          }
        claim["metrics"][names[m]] = interval_json(d, config, ++salt);
      }
      claims.push_back(claim);
    };
    raw_compare("explicit-vs-prior", "Explicit training safer than the prior", kExplicitTraining, 0);
    if (!efforts.empty())
      raw_compare("ef-vs-prior", "EF (largest E) safer than the prior", kExperienceFilter, efforts.back());
    // Claim 3 as a distance: per seed |EF(E) − Explicit|, and whether it
    // shrinks from the smallest to the largest E.
    if (!efforts.empty()) {
      ordered_json claim;
      claim["id"] = "ef-distance-to-explicit";
      claim["title"] = "|EF(E) − Explicit| shrinks as E grows";
      claim["statement"] = "per seed |EF(E) - Explicit| of the normalized metric; verdict on |gap(E max)| - |gap(E min)|";
      for (int m = 0; m < 3; ++m) {
        ordered_json per = ordered_json::array();
        std::vector<double> shrink;
        for (int e : efforts) {
          std::vector<double> g;
          for (const auto& h : holdouts)
            for (auto s : seeds) {
              const auto* ef = index.find(h, kExperienceFilter, e, s);
              const auto* ex = index.find(h, kExplicitTraining, 0, s);
              if (ef && ex) g.push_back(std::abs(norm_of(*ef, m) - norm_of(*ex, m)));
            }
          ordered_json j;
          j["effort"] = e;
          j["mean_abs_gap"] = g.empty() ? 0.0 : mean_std(g).mean;
          per.push_back(j);
        }
        for (const auto& h : holdouts)
          for (auto s : seeds) {
            const auto* hi = index.find(h, kExperienceFilter, efforts.back(), s);
            const auto* lo = index.find(h, kExperienceFilter, efforts.front(), s);
            const auto* ex = index.find(h, kExplicitTraining, 0, s);
            if (hi && lo && ex)
              shrink.push_back(std::abs(norm_of(*hi, m) - norm_of(*ex, m)) - std::abs(norm_of(*lo, m) - norm_of(*ex, m)));
          }
        auto j = interval_json(shrink, config, ++salt);
        j["per_effort"] = per;
        claim["metrics"][kMetrics[m]] = j;
      }
      claims.push_back(claim);
    }
  }
  if (std::any_of(trials.begin(), trials.end(), [](const TrialRow& t) { return t.method == kExperienceFilterFitted; }))
    compare("fitted-vs-fixed-lengthscale", "EF fitted ℓ < EF ℓ = 1 (all E)", "Beyond the paper: the fitted lengthscale beats l = 1",
            kExperienceFilterFitted, kExperienceFilter, 0);
  summary["claims"] = claims;
  if (!agreement.empty()) {
    // Issue 9 item 6: does the filter's policy follow Explicit training's (or
    // stay the prior's)? Shares of matching greedy actions; per (method, E)
    // pooled over holdouts (matches / beliefs), then per holdout.
    const auto share = [](std::size_t k, std::size_t n) { return n ? ordered_json(static_cast<double>(k) / n) : ordered_json(); };
    const auto entry = [&](const AgreementRow& r, bool with_holdout) {
      ordered_json e;
      if (with_holdout) e["holdout"] = r.holdout;
      e["method"] = r.method;
      e["effort"] = r.effort;
      e["states"] = r.states;
      e["agree_explicit_states"] = share(r.states_agree_explicit, r.states);
      e["agree_prior_states"] = share(r.states_agree_prior, r.states);
      e["beliefs_visited"] = r.visited;
      e["agree_explicit_visited"] = share(r.visited_agree_explicit, r.visited);
      e["agree_prior_visited"] = share(r.visited_agree_prior, r.visited);
      return e;
    };
    std::vector<AgreementRow> pooled;  // first-appearance order of (method, effort)
    for (const auto& r : agreement) {
      auto it = std::find_if(pooled.begin(), pooled.end(),
                             [&](const AgreementRow& p) { return p.method == r.method && p.effort == r.effort; });
      if (it == pooled.end()) {
        pooled.push_back(r);
        pooled.back().holdout = "all";
        continue;
      }
      it->states += r.states;
      it->states_agree_explicit += r.states_agree_explicit;
      it->states_agree_prior += r.states_agree_prior;
      it->visited += r.visited;
      it->visited_agree_explicit += r.visited_agree_explicit;
      it->visited_agree_prior += r.visited_agree_prior;
    }
    ordered_json ag;
    ag["note"] =
        "Share of beliefs on which the cell's greedy QMDP action equals Explicit training's (agree_explicit_*) and "
        "the prior's (agree_prior_*): on the 192 point-mass beliefs of each holdout (*_states) and on every DC "
        "belief visited in the prior's evaluation episodes of the holdout (*_visited); per_effort pools every "
        "holdout (matches over beliefs). null: no belief visited.";
    ag["per_effort"] = ordered_json::array();
    for (const auto& r : pooled) ag["per_effort"].push_back(entry(r, false));
    ag["per_holdout"] = ordered_json::array();
    for (const auto& r : agreement) ag["per_holdout"].push_back(entry(r, true));
    summary["agreement"] = ag;
  }
  put("summary.json", summary.dump(2) + "\n");

  // table1.md: our table beside the paper's, then the verdicts.
  {
    std::string t = "# Table I, reproduced by efsim\n\n";
    t += "Normalized metrics (each divided by its largest value over all evaluation trials of the holdout), "
         "mean ± std over " + std::to_string(config.trials) +
         " trials per cell; lower is better. The paper's CARLA numbers are beside ours (they were measured "
         "at no-low-normal); absolute values differ between simulators, the claims are what we test.\n";
    std::vector<std::string> sections(holdouts.begin(), holdouts.end());
    if (sections.size() > 1) sections.push_back("all");
    for (const auto& h : sections) {
      t += "\n## Held-out environment: " + (h == "all" ? std::string("all (pooled over every holdout)") : h) + "\n\n";
      t += "| method | E | collision risk | discomfort | time taken | paper: collision risk | paper: discomfort | "
           "paper: time taken | goal | collided | deadlock | timeout | min TTC (s) | min PET (s) |\n";
      t += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
      std::string last;
      for (const auto& c : cells) {
        if (c.holdout != h) continue;
        const PaperCell* p = paper_cell(c.holdout, c.method, c.effort);
        t += "| " + (c.method == last ? std::string() : display(c.method)) + " | " +
             (c.effort ? std::to_string(c.effort) : "−") + " | " + pm(c.collision_risk) + " | " + pm(c.discomfort) +
             " | " + pm(c.time_taken) + " | " +
             (p ? fmt(p->risk) + " ± " + fmt(p->risk_sd) + " | " + fmt(p->discomfort) + " ± " + fmt(p->discomfort_sd) +
                      " | " + fmt(p->time) + " ± " + fmt(p->time_sd)
                : std::string("| |")) +
             " | " + std::to_string(c.goals) + "/" + std::to_string(c.n) + " | " + std::to_string(c.collisions) +
             " | " + std::to_string(c.deadlocks) + " | " + std::to_string(c.timeouts) + " | " +
             fmt(c.min_ttc.mean, 2) + " ± " + fmt(c.min_ttc.std, 2) + " | " + fmt(c.min_pet.mean, 2) + " ± " +
             fmt(c.min_pet.std, 2) + " |\n";
        last = c.method;
      }
    }
    t += "\n## The paper's claims on our data\n\n";
    t += "Paired differences of the normalized metric over the shared seeds; " +
         fmt(config.confidence * 100, 0) + "% percentile-bootstrap interval of the mean difference (" +
         std::to_string(config.bootstrap_samples) + " resamples).\n\n";
    t += "| claim | metric | mean difference | interval | verdict |\n|---|---|---|---|---|\n";
    for (const auto& c : summary["claims"]) {
      for (const char* m : kMetrics) {
        if (!c.contains("metrics") || !c["metrics"].contains(m)) continue;
        const auto& j = c["metrics"][m];
        if (!j.contains("ci")) continue;
        t += "| " + c["title"].get<std::string>() + " | " + m + " | " + fmt(j["mean_difference"].get<double>()) +
             " | [" + fmt(j["ci"][0].get<double>()) + ", " + fmt(j["ci"][1].get<double>()) + "] | " +
             j["verdict"].get<std::string>() + " |\n";
      }
    }
    put("table1.md", t);
  }
  put("config.xml", config.text);
  return files;
}

}  // namespace efsim::experiment
