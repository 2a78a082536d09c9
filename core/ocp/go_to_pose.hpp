#pragma once
// The controls a cold start rolls out for a parking problem, the same for every solver so
// that both start from the same plan: a smooth go-to-pose feedback (Aicardi et al., 1995).
#include "core/model/types.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

// In polar coordinates: rho the distance to the goal, a the bearing of the goal from the
// robot's heading, b the goal's heading from the bearing line; behind the robot it reverses.
// Rolled out, it gives the parking problem a start that already turns toward the goal; the
// roll-out of u_r = 0 would leave a pure sideways goal (parallel-0) on a symmetric saddle
// that Ipopt needs 100+ iterations to leave.
Control goToPose(const State& x, const ReferenceSample& goal);

}  // namespace wmr
