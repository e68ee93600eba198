// Model JSON reader: parsed or refused with a message; a parsed model
// written back must read back to the same text.
#include <stdexcept>

#include "planner/model_file.h"
#include "tests/fuzz/fuzz_common.h"

using namespace efsim::planner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ModelFile m;
  try {
    m = model_from_json_text(efsim::fuzz::input(data, size), "fuzz.json");
  } catch (const std::exception& e) {
    efsim::fuzz::check_message(e);
    return 0;
  }
  const std::string text = model_to_json_text(m);
  const ModelFile back = model_from_json_text(text, "written.json");  // must not throw
  if (model_to_json_text(back) != text) std::abort();
  return 0;
}
