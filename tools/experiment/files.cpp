#include "tools/experiment/files.h"

#include "planner/atomic_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace efsim::experiment {

std::string content_hash(std::string_view data) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : data) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot read");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string build_id() {
  for (const char* self : {"/proc/self/exe", "/proc/curproc/file"}) {
    std::ifstream in(self, std::ios::binary);
    if (in) return content_hash(read_file(self));
  }
  return std::string("version ") + EFSIM_VERSION;
}

void write_file_atomic(const std::filesystem::path& path, std::string_view data) {
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  planner::write_file_atomic(path, data);
}

void remove_stale_temporaries(const std::filesystem::path& dir) { planner::remove_stale_temporaries(dir); }

}  // namespace efsim::experiment
