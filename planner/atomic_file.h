// Writing a file so that it is either complete or absent (SPEC §8): the bytes
// go to a temporary sibling "NAME.tmp-PID", which is renamed over NAME only
// once it is whole. It lives in planner/ because every library of ours that
// writes files depends on the planner; it is the one such writer.
#pragma once
#include <filesystem>
#include <string_view>

namespace efsim::planner {

// Throws std::runtime_error "PATH: cannot open for writing" / "PATH: write
// failed" (and removes the temporary) on failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view data);

// The temporary name write_file_atomic uses for `path` in this process.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Removes leftovers "*.tmp-*" of a killed run in `dir` (not recursive).
void remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace efsim::planner
