// Progress of a long stage on stderr: stage name, items done, rate and time
// left. On a terminal it redraws one line (at most 10 times a second);
// otherwise it prints a line at every 10 % so logs stay short.
#pragma once
#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <string>

namespace efsim::experiment {

class Progress {
 public:
  Progress(std::ostream* out, bool terminal, std::string stage, std::size_t total, std::string unit);
  void add(std::size_t n = 1);  // thread-safe
  void finish();                // prints the final line once
  ~Progress();

 private:
  void print(std::size_t done, bool final);
  std::ostream* out_;
  bool terminal_;
  std::string stage_, unit_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_, last_;
  std::size_t last_decile_ = 0;
  bool finished_ = false;
};

}  // namespace efsim::experiment
