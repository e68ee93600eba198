// Episode trace (trace.csv) reader of `efsim plot`: parsed or refused with a
// NAME:LINE message.
#include <stdexcept>

#include "render/episode_plots.h"
#include "tests/fuzz/fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)efsim::render::parse_trace_csv(efsim::fuzz::input(data, size), "fuzz.csv");
  } catch (const std::exception& e) {
    efsim::fuzz::check_message(e);
  }
  return 0;
}
