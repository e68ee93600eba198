// The constant (always-go) policy.
#include "planner/constant_policy.h"

#include <stdexcept>
#include <string>

#include "planner/stop_uncontrolled.h"

namespace efsim::planner {

ConstantPolicy::ConstantPolicy(std::size_t num_actions, int action)
    : num_actions_(num_actions), action_(action) {
  if (action < 0 || static_cast<std::size_t>(action) >= num_actions)
    throw std::invalid_argument("constant policy: action " + std::to_string(action) + " out of range (" +
                                std::to_string(num_actions) + " actions)");
}

std::vector<double> ConstantPolicy::values(std::span<const double>) const {
  std::vector<double> v(num_actions_, 0.0);
  v[static_cast<std::size_t>(action_)] = 1.0;
  return v;
}

ConstantPolicy always_go_policy() {
  return ConstantPolicy(static_cast<std::size_t>(kNumActions), static_cast<int>(Action::go));
}

}  // namespace efsim::planner
