// Cassandra's .pomdp text format (the format of pomdp-solve, SARSOP, APPL):
// reading any such file into a Pomdp and writing a Pomdp so that reading it
// back gives identical numbers.
//
// Supported: `discount:`, `values: reward|cost` (cost negates), `states:`,
// `actions:`, `observations:` as a count or a list of names, `start:` as
// `uniform`, |S| probabilities, or one state; `start include: ...` /
// `start exclude: ...` (uniform over the listed / the other states); omitted
// start = uniform. `T:`/`O:` as one entry (`T: a : s : s' p`), a row
// (`T: a : s` then |S| numbers or `uniform`), or a whole matrix (`T: a` then
// |S| rows, or `uniform`, or `identity`); `R: a : s : s' : o v`, `R: a : s : s'`
// then |O| values, `R: a : s` then |S|x|O| values. `*` matches everything;
// names or 0-based indices; later entries override earlier ones; `#` starts
// a comment. Rewards that depend on s' or o are reduced to the expected
// R(s,a) = Σ_{s'} T(s'|s,a) Σ_o Z(o|s',a) R(s,a,s',o).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "planner/pomdp.h"

namespace efsim::planner {

// Limits of the reader, each refused as "NAME:LINE: ..." before the memory is
// taken. Memory while reading is about 16 bytes per probability written plus
// 40 bytes per (state, action) row, so at the limits a file needs < 1 GB.
inline constexpr std::size_t kPomdpMaxElements = 1'000'000;  // states, actions, observations each
inline constexpr std::size_t kPomdpMaxRows = 4'000'000;      // |S|·|A|
inline constexpr std::size_t kPomdpMaxWrites = 10'000'000;   // probabilities written to T, and to O (wildcards expanded)
// T rows, O rows and the start belief may sum to 1 within this (the Cassandra
// reference parser of pomdp-solve and SARSOP uses EPSILON 1e-5); they are then
// renormalized, and further off is an error.
inline constexpr double kPomdpSumTolerance = 1e-5;

// Parses and validates. Every error is std::runtime_error "NAME:LINE: message".
// When `notes` is given, renormalized sums are reported there, one line per
// family: "NAME:LINE: T: action 0 (a), state 3 (s): row sums to 0.9999995;
// renormalized (12 T rows in all)".
Pomdp parse_pomdp(const std::string& text, const std::string& source_name,
                  std::vector<std::string>* notes = nullptr);
Pomdp read_pomdp_file(const std::string& path, std::vector<std::string>* notes = nullptr);

// The .pomdp text of a (valid) Pomdp: names, discount, `values: reward`,
// start if given, T and Z as single entries (sparse rows) or whole rows
// (dense ones), R as `R: a : s : * : * v` for every nonzero reward; numbers
// printed with %.17g so they read back bit for bit. Throws
// std::invalid_argument if a name cannot be written (empty, whitespace, ':', '#').
std::string pomdp_to_text(const Pomdp& pomdp);
void write_pomdp_file(const std::string& path, const Pomdp& pomdp);  // atomic: tmp + rename

}  // namespace efsim::planner
