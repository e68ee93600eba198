// Helpers for end-to-end tests of the efsim binary: run it with arguments,
// capture exit status, stdout and stderr; make a fresh temporary folder.
#pragma once
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace efsim::test {

struct CliResult {
  int status = -1;  // exit status (128+N when killed by signal N)
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A new empty folder under the system temp dir, removed when the object dies.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::random_device rd;
    path = std::filesystem::temp_directory_path() /
           ("efsim-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& name) const { return path / name; }
};

// Runs `ENV efsim ARGS` through /bin/sh (ARGS is a shell-quoted string; ENV
// assignments such as "PATH=/x", or empty).
inline CliResult run_efsim_env(const std::string& env, const std::string& args) {
  TempDir tmp;
  const auto out = tmp / "stdout", err = tmp / "stderr";
  const std::string cmd = env + (env.empty() ? "" : " ") + "'" + EFSIM_BINARY + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "' </dev/null";
  const int raw = std::system(cmd.c_str());
  CliResult r;
  if (WIFEXITED(raw)) r.status = WEXITSTATUS(raw);
  else if (WIFSIGNALED(raw)) r.status = 128 + WTERMSIG(raw);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// Runs `efsim ARGS` through /bin/sh (ARGS is a shell-quoted string).
inline CliResult run_efsim(const std::string& args) { return run_efsim_env("", args); }

}  // namespace efsim::test
