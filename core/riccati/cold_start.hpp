#pragma once
// Starts of the structured solver, in its stage-wise iterate and without allocation: the
// cold roll-out of core/nmpc/warm_start.cpp (a go-to-pose feedback for parking, u_r for
// tracking, clamped into (21)) and the control of the interval a warm start appends.
#include <vector>

#include "core/ocp/ocp.hpp"
#include "core/riccati/ipm_memory.hpp"

namespace wmr::riccati {

// The roll-out from x0; multipliers cleared (hasDuals = false).
void coldStart(const Ocp& ocp, const State& x0, const std::vector<ReferenceSample>& refs,
               Iterate& it);

// The shifted plan of a warm start: the appended interval driven by the mean of u_r at
// t + (N-1) dt and t + N dt, as core/nmpc's shift (docs/theory.md explains why not (15)).
void shiftForWarmStart(const Ocp& ocp, const std::vector<ReferenceSample>& refs, Iterate& it);

}  // namespace wmr::riccati
