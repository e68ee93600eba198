// Where the shipped world files are found (see commands.h).
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "tools/efsim/commands.h"

namespace efsim::cli {

std::string shipped_world_file(const std::string& name) {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates = {fs::path("worlds") / name};
  // An installed efsim: PREFIX/bin/efsim finds PREFIX/share/efsim/worlds
  // whatever the prefix was at configure time (a relocated or
  // `cmake --install --prefix` tree), through the executable's own path.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back((exe.parent_path() / EFSIM_DATA_DIR_FROM_BIN / name).lexically_normal());
  candidates.push_back(fs::path(EFSIM_SOURCE_DIR) / "worlds" / name);  // a build tree
  for (const auto& p : candidates)
    if (fs::exists(p, ec)) return p.string();
  return (fs::path("worlds") / name).string();  // absent: the loader's error names it
}

}  // namespace efsim::cli
