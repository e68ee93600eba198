// Rewrites the generated parameter tables of worlds/README.md from the
// settings tables (worlds/world_params_doc.h):
//   cmake --build build --target world_params_doc
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include "planner/atomic_file.h"
#include "worlds/world_params_doc.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: efsim_world_params_doc worlds/README.md\n");
    return 2;
  }
  try {
    std::ifstream in(argv[1], std::ios::binary);
    if (!in) throw std::runtime_error(std::string(argv[1]) + ": cannot open");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string before = ss.str();
    const std::string after = efsim::worlds::replace_params_block(before, efsim::worlds::world_params_markdown());
    if (after != before) efsim::planner::write_file_atomic(argv[1], after);
    std::printf("%s: %s\n", argv[1], after == before ? "up to date" : "parameter tables rewritten");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "efsim_world_params_doc: %s\n", e.what());
    return 1;
  }
}
