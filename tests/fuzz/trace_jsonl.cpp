// Planner trace (trace.jsonl) reader: parsed or refused with a message; a
// parsed trace written back must read back to the same lines.
#include <stdexcept>

#include "tests/fuzz/fuzz_common.h"
#include "tools/debug/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<efsim::debug::TraceStep> steps;
  try {
    steps = efsim::debug::parse_trace(efsim::fuzz::input(data, size), "fuzz.jsonl");
  } catch (const std::exception& e) {
    efsim::fuzz::check_message(e);
    return 0;
  }
  std::string text;
  for (const auto& s : steps) text += efsim::debug::trace_line(s) + "\n";
  const auto back = efsim::debug::parse_trace(text, "written.jsonl");  // must not throw
  std::string again;
  for (const auto& s : back) again += efsim::debug::trace_line(s) + "\n";
  if (again != text) std::abort();
  return 0;
}
