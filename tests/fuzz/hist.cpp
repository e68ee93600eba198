// History (.hist) reader: parsed or refused with a message; parsed
// histories written back must read back to the same text.
#include <sstream>
#include <stdexcept>

#include "planner/history_io.h"
#include "tests/fuzz/fuzz_common.h"

using namespace efsim::planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<EpisodeHistory> h;
  try {
    std::istringstream in(efsim::fuzz::input(data, size));
    h = read_histories(in, "fuzz.hist");
  } catch (const std::runtime_error& e) {
    efsim::fuzz::check_message(e);
    return 0;
  }
  std::ostringstream out;
  try {
    write_histories(out, h);
  } catch (const std::invalid_argument& e) {  // e.g. an env name the writer refuses
    efsim::fuzz::check_message(e);
    return 0;
  }
  std::istringstream again(out.str());
  const auto back = read_histories(again, "written.hist");  // must not throw
  std::ostringstream out2;
  write_histories(out2, back);
  if (out2.str() != out.str()) std::abort();
  return 0;
}
