// File helpers of the experiment: content hashes that key cached stages, and
// atomic writes (a temporary name in the same folder, then rename), so an
// interrupted run never leaves a half-written file under a final name.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace efsim::experiment {

// 64-bit FNV-1a, printed as 16 hex digits: stable across platforms and runs.
std::string content_hash(std::string_view data);
std::string read_file(const std::filesystem::path& path);  // throws "PATH: cannot read"
// An id of the running efsim build for cache keys: the content hash of the
// executable where the OS names it (/proc/self/exe on Linux,
// /proc/curproc/file on the BSDs), else the version string alone (there a
// rebuild with the same version may reuse stale cached stages: delete the
// output folder after rebuilding).
std::string build_id();
void write_file_atomic(const std::filesystem::path& path, std::string_view data);
// Removes leftovers "*.tmp-*" of a killed run in `dir` (non-recursive).
void remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace efsim::experiment
