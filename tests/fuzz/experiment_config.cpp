// Experiment config (XML) reader: parsed or refused with a FILE:LINE message.
#include <stdexcept>

#include "tests/fuzz/fuzz_common.h"
#include "tools/experiment/config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)efsim::experiment::parse_experiment_config(efsim::fuzz::input(data, size), "fuzz/table1.xml",
                                                    efsim::planner::EnvironmentSpace::paper());
  } catch (const std::exception& e) {
    efsim::fuzz::check_message(e);
  }
  return 0;
}
