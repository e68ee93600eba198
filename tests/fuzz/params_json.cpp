// Prior-parameter JSON reader (--params): parsed or refused with a message.
#include <stdexcept>

#include "planner/model_file.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)efsim::planner::params_from_json_text(efsim::fuzz::input(data, size), "fuzz.json");
  } catch (const std::exception& e) {
    efsim::fuzz::check_message(e);
  }
  return 0;
}
