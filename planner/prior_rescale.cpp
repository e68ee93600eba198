#include "planner/prior_rescale.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace efsim::planner {

StopUncontrolledParams rescale_transitions(const StopUncontrolledParams& params, double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw std::invalid_argument("rescale_transitions: factor " + std::to_string(factor) + " is not > 0");
  params.validate();
  // lambda^f of a chain's second eigenvalue; a negative one has no real
  // non-integer power (the chain alternates, it has no rate).
  const auto power = [&](double lambda, const char* key) {
    if (lambda < 0 && factor != std::floor(factor))
      throw std::invalid_argument(std::string("rescale_transitions: ") + key +
                                  ": the chain alternates (eigenvalue " + std::to_string(lambda) +
                                  " < 0), no rate for a non-integer number of steps");
    return std::pow(lambda, factor);
  };
  StopUncontrolledParams p = params;
  p.pos_stays = std::pow(params.pos_stays, factor);
  p.pos_stays_edge = std::pow(params.pos_stays_edge, factor);
  p.blocking_changes = (1.0 - power(1.0 - 2.0 * params.blocking_changes, "blocking_changes")) / 2.0;
  const double c = params.aggressiveness_changes;
  const double q = (1.0 - c) / (1.0 + 3.0 * c);
  const double qf = 1.0 / 3.0 + 2.0 / 3.0 * power((3.0 * q - 1.0) / 2.0, "aggressiveness_changes");
  p.aggressiveness_changes = (1.0 - qf) / (1.0 + 3.0 * qf);
  p.clr_line_of_sight_changes = 1.0 - std::pow(1.0 - params.clr_line_of_sight_changes, factor);
  p.validate();
  return p;
}

}  // namespace efsim::planner
