// efsim explain's accounts (see explain.h).
#include "tools/debug/explain.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <stdexcept>

namespace efsim::debug {
namespace {

using planner::Action;
using planner::DecisionReason;

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buf[512];
  va_list ap;
  va_start(ap, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, ap);
  va_end(ap);
  return buf;
}

const char* name(Action a) { return planner::action_name(a); }

const DcTrace* find_dc(const TraceStep& s, int rival) {
  for (const auto& d : s.dcs)
    if (d.rival == rival) return &d;
  return nullptr;
}

const planner::FactorMarginal* find_marginal(const DcTrace& d, const std::string& factor) {
  for (const auto& m : d.marginals)
    if (m.factor == factor) return &m;
  return nullptr;
}

std::string observation_long(const DcTrace& d) {
  if (!d.observation) return "none (not perceived: prediction-only update)";
  std::string out;
  for (const auto& [f, v] : *d.observation) out += (out.empty() ? "" : " ") + f + "=" + v;
  return out;
}

std::string observation_short(const DcTrace& d) {
  if (!d.observation) return "-";
  std::string out;
  for (const auto& [f, v] : *d.observation) out += (out.empty() ? "" : "-") + v;
  return out;
}

// "stop -12.50, edge -20.10, go -40.30 -> wants stop, by 7.60 over edge"
std::string values_line(const DcTrace& d) {
  std::string out;
  std::size_t best = 0, second = d.values.size();
  for (std::size_t a = 0; a < d.values.size(); ++a) {
    out += format("%s%s %.2f", a ? ", " : "", name(static_cast<Action>(a)), d.values[a]);
    if (d.values[a] > d.values[best]) best = a;
  }
  for (std::size_t a = 0; a < d.values.size(); ++a)
    if (a != best && (second == d.values.size() || d.values[a] > d.values[second])) second = a;
  out += format(" -> wants %s", name(d.wanted));
  if (second < d.values.size())
    out += format(", by %.2f over %s", d.values[best] - d.values[second], name(static_cast<Action>(second)));
  return out;
}

void describe_dc(std::string& out, const DcTrace& d, const char* role) {
  out += format("DC of rival %d%s: %s%s%s\n", d.rival, role, d.perceived ? "perceived" : "not perceived",
                d.created ? ", new this step (uniform belief + first observation)" : "",
                d.fallback ? ", impossible observation under the model: prediction used (fallback)" : "");
  out += "  observation: " + observation_long(d) + "\n";
  out += "  believes: " + planner::leading_belief_text(d.marginals) + "\n";
  out += "  values: " + values_line(d) + "\n";
}

// What moved between two consecutive steps.
std::string changes(const TraceStep& prev, const TraceStep& cur) {
  std::vector<std::string> parts;
  if (prev.applied != cur.applied) parts.push_back(format("applied %s -> %s", name(prev.applied), name(cur.applied)));
  if (!prev.released && cur.released) parts.push_back("stop sign released");
  for (const auto& d : cur.dcs)
    if (!find_dc(prev, d.rival)) parts.push_back(format("new DC %d", d.rival));
  for (int r : cur.dropped) parts.push_back(format("dropped DC %d", r));
  for (const auto& d : cur.dcs) {
    const DcTrace* p = find_dc(prev, d.rival);
    if (!p) continue;
    if (p->wanted != d.wanted)
      parts.push_back(format("rival %d wants %s -> %s", d.rival, name(p->wanted), name(d.wanted)));
    for (const auto& m : d.marginals) {
      const auto* pm = find_marginal(*p, m.factor);
      if (!pm) continue;
      // Name the value that gained most (for two values, the one the
      // belief moved towards); else the one that lost most.
      double gain = 0, loss = 0;
      std::size_t gv = 0, lv = 0;
      std::vector<double> before(m.values.size(), 0.0);
      for (std::size_t k = 0; k < m.values.size(); ++k) {
        for (const auto& [v0, p0] : pm->values)
          if (v0 == m.values[k].first) before[k] = p0;
        const double dlt = m.values[k].second - before[k];
        if (dlt > gain) gain = dlt, gv = k;
        if (dlt < loss) loss = dlt, lv = k;
      }
      const std::size_t pick = gain > kBeliefShiftThreshold ? gv : lv;
      const double best_shift = gain > kBeliefShiftThreshold ? gain : loss;
      const std::string& value = m.values[pick].first;
      const double after = m.values[pick].second;
      if (std::abs(best_shift) > kBeliefShiftThreshold)
        parts.push_back(format("rival %d %s=%s %.2f -> %.2f", d.rival, m.factor.c_str(), value.c_str(), before[pick], after));
    }
  }
  if (parts.empty()) return "no change";
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace

std::size_t nearest_step(const std::vector<TraceStep>& steps, double t) {
  if (steps.empty()) throw std::invalid_argument("explain: the trace has no step");
  std::size_t best = 0;
  for (std::size_t i = 1; i < steps.size(); ++i)
    if (std::abs(steps[i].t - t) < std::abs(steps[best].t - t)) best = i;  // strict: the earlier keeps a tie
  return best;
}

std::string explain_at(const std::vector<TraceStep>& steps, double t) {
  const std::size_t i = nearest_step(steps, t);
  const TraceStep& s = steps[i];
  std::string out;
  if (t < steps.front().t || t > steps.back().t)
    out += format("note: t = %.2f s is outside the episode (%.2f .. %.2f s); showing the nearest step\n", t,
                  steps.front().t, steps.back().t);
  out += format("t = %.2f s (step %d): the ego applied %s (ego_pos %s, speed %.2f m/s after the step, visibility %.2f)\n", s.t, s.step,
                name(s.applied), s.position.c_str(), s.speed, s.visibility);

  const DcTrace* focus = nullptr;
  switch (s.decided_by.reason) {
    case DecisionReason::decision_component:
      focus = find_dc(s, s.decided_by.rival);
      out += format("decided by: the DC of rival %d (the safest wish of %zu DC%s)\n", s.decided_by.rival,
                    s.dcs.size(), s.dcs.size() == 1 ? "" : "s");
      break;
    case DecisionReason::stop_sign_rule: {
      const int planner_rival = deciding_dc(s.dcs, s.planned);
      focus = planner_rival >= 0 ? find_dc(s, planner_rival) : nullptr;
      out += "decided by: the stop-sign rule (not released yet: drive to the line, stand still there for the hold time)";
      if (focus)
        out += format("; the DCs planned %s (DC of rival %d)\n", name(s.planned), planner_rival);
      else
        out += format("; planned %s (no DC)\n", name(s.planned));
      break;
    }
    case DecisionReason::no_dc:
      out += "decided by: no DC -> go (no rival perceived or remembered, or the always-go policy)\n";
      break;
  }
  if (focus) describe_dc(out, *focus, s.decided_by.reason == DecisionReason::decision_component ? "" : " (planned)");

  std::string others;
  for (const auto& d : s.dcs) {
    if (focus && d.rival == focus->rival) continue;
    others += format("%srival %d wants %s%s", others.empty() ? "" : ", ", d.rival, name(d.wanted),
                     d.perceived ? "" : " (unseen)");
  }
  out += "other DCs: " + (others.empty() ? std::string("none") : others) + "\n";
  if (i == 0)
    out += "since: first step of the episode\n";
  else {
    std::string c = changes(steps[i - 1], s);
    if (c == "no change") {
      std::size_t first = i;  // the start of this run of the same applied action
      while (first > 0 && steps[first - 1].applied == s.applied) --first;
      c += format(" (%s since t = %.2f s)", name(s.applied), steps[first].t);
    }
    out += format("since t = %.2f s: ", steps[i - 1].t) + c + "\n";
  }
  return out;
}

std::string explain_rival(const std::vector<TraceStep>& steps, int rival, const std::string& source) {
  std::vector<std::size_t> rows;
  std::vector<int> all;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    for (const auto& d : steps[i].dcs) {
      if (d.rival == rival) rows.push_back(i);
      if (std::find(all.begin(), all.end(), d.rival) == all.end()) all.push_back(d.rival);
    }
  }
  if (rows.empty()) {
    std::sort(all.begin(), all.end());
    std::string list;
    for (int r : all) list += (list.empty() ? "" : ", ") + std::to_string(r);
    throw std::runtime_error("rival " + std::to_string(rival) + ": no DC in " + source +
                             " (rivals with a DC: " + (list.empty() ? "none" : list) + ")");
  }
  std::string out = format("rival %d: a DC at %zu of %zu steps, t = %.2f .. %.2f s ('*': this DC decided)\n", rival,
                           rows.size(), steps.size(), steps[rows.front()].t, steps[rows.back()].t);
  out += format("%7s %4s  %-32s %-12s %-10s %-10s %9s %9s %9s  %-6s %s\n", "t", "seen", "observation", "rival_pos",
                "blocking", "los", "stop", "edge", "go", "wanted", "applied");
  auto lead = [](const DcTrace& d, const char* factor) {
    const auto* m = find_marginal(d, factor);
    if (!m) return std::string("?");
    const auto& [v, p] = m->leading();
    return format("%s %.2f", v.c_str(), p);
  };
  for (std::size_t i : rows) {
    const TraceStep& s = steps[i];
    const DcTrace& d = *find_dc(s, rival);
    const bool decided = s.decided_by.reason == DecisionReason::decision_component && s.decided_by.rival == rival;
    out += format("%7.2f %4s  %-32s %-12s %-10s %-10s %9.2f %9.2f %9.2f  %-6s %s%s\n", s.t, d.perceived ? "yes" : "no",
                  observation_short(d).c_str(), lead(d, "rival_pos").c_str(), lead(d, "rival_blocking").c_str(),
                  lead(d, "clr_line_of_sight").c_str(), d.values[0], d.values[1], d.values[2], name(d.wanted),
                  name(s.applied), decided ? " *" : "");
  }
  return out;
}

}  // namespace efsim::debug
