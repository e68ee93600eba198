// Cooperative interruption of long runs: SIGINT and SIGTERM set a flag that
// the experiment polls between episodes, so a killed run stops at an episode
// boundary, writes nothing partial, and can be resumed. The flag is
// process-wide because signals are; it is the one global of the project.
#pragma once
#include <stdexcept>

namespace efsim::experiment {

struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted; rerun the same command to resume") {}
};

// Installs the handlers for its lifetime and restores the previous ones after.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

bool interrupt_requested();
void throw_if_interrupted();  // throws Interrupted

}  // namespace efsim::experiment
