#include "tools/experiment/progress.h"

#include <cstdio>

namespace efsim::experiment {

Progress::Progress(std::ostream* out, bool terminal, std::string stage, std::size_t total,
                   std::string unit)
    : out_(out), terminal_(terminal), stage_(std::move(stage)), unit_(std::move(unit)), total_(total),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::add(std::size_t n) {
  const std::size_t done = done_.fetch_add(n) + n;
  if (!out_) return;
  const auto now = std::chrono::steady_clock::now();
  std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock() || finished_) return;
  if (terminal_) {
    if (now - last_ < std::chrono::milliseconds(100) && done < total_) return;
  } else {
    const std::size_t decile = total_ ? done * 10 / total_ : 10;
    if (decile <= last_decile_ || done >= total_) return;
    last_decile_ = decile;
  }
  last_ = now;
  print(done, false);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_ || !out_) return;
  finished_ = true;
  print(done_.load(), true);
}

void Progress::print(std::size_t done, bool final) {
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = secs > 0 ? static_cast<double>(done) / secs : 0;
  char buf[256];
  if (final)
    std::snprintf(buf, sizeof buf, "[%s] %zu/%zu %s in %.1f s (%.0f/s)", stage_.c_str(), done, total_,
                  unit_.c_str(), secs, rate);
  else
    std::snprintf(buf, sizeof buf, "[%s] %zu/%zu %s  %.0f/s  %.0f s left", stage_.c_str(), done, total_,
                  unit_.c_str(), rate, rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0);
  if (terminal_) *out_ << "\r\033[K" << buf << (final ? "\n" : "") << std::flush;
  else *out_ << buf << "\n" << std::flush;
}

}  // namespace efsim::experiment
