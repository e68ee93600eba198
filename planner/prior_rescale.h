// Prior transition numbers given for one time step, re-expressed for the
// planner's step (issue 9, item 1: one time scale for the prior, the counts
// and the planner).
#pragma once
#include "planner/stop_uncontrolled.h"

namespace efsim::planner {

// The transition parameters re-expressed for a planner step `factor` times
// as long as the step they were given for (factor = planner step / prior
// step; issue 9: a prior stated per 0.5 s used by a 0.05 s planner has
// factor 0.1). Each factor's chain is converted exactly for that many steps:
// position dwell p -> p^f (geometric dwell in a position); rival_blocking, a
// symmetric two-state chain with flip c -> (1 - (1 - 2c)^f) / 2;
// rival_aggressiveness, the symmetric three-state chain of T with stay
// q = (1 - c)/(1 + 3c) -> 1/3 + 2/3 ((3q - 1)/2)^f, back to c; line of sight,
// a one-way hazard c -> 1 - (1 - c)^f. Observation and reward parameters are
// unchanged. Throws std::invalid_argument naming the field when the chain
// oscillates (blocking flip > 0.5, aggressiveness stay < 1/3) and f is not an
// integer, or when factor is not > 0.
StopUncontrolledParams rescale_transitions(const StopUncontrolledParams& params, double factor);

}  // namespace efsim::planner
