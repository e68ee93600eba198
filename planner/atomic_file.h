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

// Throws std::runtime_error "PATH: is a directory (want a file name)" when
// `path` names an existing directory: checked before any work writes output.
void refuse_directory(const std::filesystem::path& path);

// Renames a complete temporary over `path`; on failure removes the temporary
// and throws std::runtime_error "PATH: cannot replace (REASON)".
void move_into_place(const std::filesystem::path& tmp, const std::filesystem::path& path);

// The temporary name write_file_atomic uses for `path` in this process.
std::filesystem::path temporary_sibling(const std::filesystem::path& path);

// Removes leftovers "*.tmp-*" of a killed run in `dir` (not recursive).
void remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace efsim::planner
