// Cassandra .pomdp reader: any input is parsed or refused with a message; a
// parsed model written back by pomdp_to_text must read back identically.
#include <stdexcept>

#include "planner/pomdp_file.h"
#include "tests/fuzz/fuzz_common.h"

using namespace efsim::planner;

namespace {
bool same_rows(const std::vector<SparseRows>& a, const std::vector<SparseRows>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].row_start != b[i].row_start || a[i].entries.size() != b[i].entries.size()) return false;
    for (std::size_t k = 0; k < a[i].entries.size(); ++k)
      if (a[i].entries[k].col != b[i].entries[k].col || a[i].entries[k].p != b[i].entries[k].p) return false;
  }
  return true;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Pomdp m;
  try {
    m = parse_pomdp(efsim::fuzz::input(data, size), "fuzz.pomdp");
  } catch (const std::runtime_error& e) {
    efsim::fuzz::check_message(e);
    return 0;
  }
  // The round trip is about exactness, not scale: a 4-million-row model read
  // from a few bytes (`T: * identity`) would be written as hundreds of MB.
  std::size_t entries = 0;
  for (const auto& t : m.T) entries += t.entries.size();
  for (const auto& z : m.Z) entries += z.entries.size();
  if (entries > 100000) return 0;
  std::string text;
  try {
    text = pomdp_to_text(m);
  } catch (const std::invalid_argument& e) {  // a name the format cannot hold
    efsim::fuzz::check_message(e);
    return 0;
  }
  const Pomdp back = parse_pomdp(text, "written.pomdp");  // must not throw
  if (back.state_names != m.state_names || back.action_names != m.action_names ||
      back.observation_names != m.observation_names || back.discount != m.discount || back.start != m.start ||
      !same_rows(back.T, m.T) || !same_rows(back.Z, m.Z))
    std::abort();
  // Rewards are reduced to R(s,a) and written with %.17g: they read back exactly.
  if (back.R != m.R) std::abort();
  return 0;
}
