// One table per settings struct: every numeric parameter declared once with
// its name (XML attribute / JSON key), the member it fills, its range, unit
// and doc (issue 11 item 7). The default is the struct's own member
// initializer (read from a value-initialized struct), so it too is written
// once. Readers (world XML, params JSON), validation, the generated
// documentation tables and --help text all iterate the same table; adding a
// parameter is one member plus one table line.
//
//   inline constexpr planner::Param<EpisodeSettings> kEpisodeParams[] = {
//       {"dt_s", &EpisodeSettings::dt_s, 1e-3, 1, "s", "simulation step"},
//       ...};
//
// Header-only, no dependencies: used by planner/ (prior-model parameters)
// and by agents/ and worlds/ (world-file settings).
#pragma once
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <cstddef>
#include <string>

namespace efsim::planner {

inline constexpr double kParamInf = std::numeric_limits<double>::infinity();

enum class Lower { closed, open };  // lo <= x  or  lo < x

template <class S>
struct Param {
  const char* name;            // XML attribute / JSON key
  double S::*real = nullptr;   // the member (one of real / whole)
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  const char* unit = "";       // "m", "s", "km/h", "" (a ratio or a count)
  const char* doc = "";
  Lower lower = Lower::closed;
  int S::*whole = nullptr;     // a whole-number member (then real is null)
  bool upper_open = false;     // x < hi (e.g. a discount in [0,1))

  constexpr Param(const char* n, double S::*m, double l, double h, const char* u, const char* d,
                  Lower lw = Lower::closed, bool hi_open = false)
      : name(n), real(m), lo(l), hi(h), unit(u), doc(d), lower(lw), upper_open(hi_open) {}
  constexpr Param(const char* n, int S::*m, double l, double h, const char* u, const char* d)
      : name(n), lo(l), hi(h), unit(u), doc(d), whole(m) {}

  double get(const S& s) const { return real ? s.*real : static_cast<double>(s.*whole); }
  void set(S& s, double v) const {
    if (real) s.*real = v;
    else s.*whole = static_cast<int>(v);
  }
  bool in_range(double v) const {
    if (!std::isfinite(v)) return false;
    if (lower == Lower::open ? !(v > lo) : v < lo) return false;
    if (upper_open ? !(v < hi) : v > hi) return false;
    return !whole || v == std::floor(v);
  }
};

// A number as the documentation prints it: a whole number in full, else the
// shortest %g that reads back.
inline std::string param_number(double v) {
  if (std::isinf(v)) return v > 0 ? "∞" : "-∞";
  char buf[40];
  if (v == std::floor(v) && std::abs(v) < 1e15) {  // 30, not 3e+01
    std::snprintf(buf, sizeof buf, "%.0f", v);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

// "[0.001, 1]", "(0, 3600]", "[0, 1)", "0..1000" (whole numbers), "any".
template <class S>
std::string param_range(const Param<S>& p) {
  const bool lo_inf = std::isinf(p.lo), hi_inf = std::isinf(p.hi);
  if (p.whole) return param_number(p.lo) + ".." + param_number(p.hi);
  if (lo_inf && hi_inf) return "any finite";
  if (hi_inf) return std::string(p.lower == Lower::open ? "> " : ">= ") + param_number(p.lo);
  if (lo_inf) return "<= " + param_number(p.hi);
  return std::string(p.lower == Lower::open ? "(" : "[") + param_number(p.lo) + ", " + param_number(p.hi) +
         (p.upper_open ? ")" : "]");
}

// A Markdown table: | attribute | default | range | unit | meaning |, the
// defaults read from a value-initialized S.
template <class S, std::size_t N>
std::string param_table_markdown(const Param<S> (&table)[N], const char* first_column = "attribute") {
  static const S defaults{};  // static: GCC 12 warns maybe-uninitialized through the member pointer
  std::string out = std::string("| ") + first_column + " | default | range | unit | meaning |\n|---|---|---|---|---|\n";
  for (const auto& p : table)
    out += std::string("| `") + p.name + "` | " + param_number(p.get(defaults)) + " | " + param_range(p) + " | " +
           (*p.unit ? p.unit : "—") + " | " + p.doc + " |\n";
  return out;
}

// The names, comma-separated (for --help text).
template <class S, std::size_t N>
std::string param_names(const Param<S> (&table)[N]) {
  std::string out;
  for (const auto& p : table) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

}  // namespace efsim::planner
