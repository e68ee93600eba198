// World XML reader: parsed or refused with a FILE:LINE message.
#include <stdexcept>

#include "tests/fuzz/fuzz_common.h"
#include "worlds/world_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)efsim::worlds::parse_world(efsim::fuzz::input(data, size), "fuzz.xml");
  } catch (const std::exception& e) {
    efsim::fuzz::check_message(e);
  }
  return 0;
}
