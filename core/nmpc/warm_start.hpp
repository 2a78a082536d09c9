#pragma once
// Starting points of the NLP: cold (a roll-out of the reference controls) or warm (the
// previous solution shifted by one interval, primal and dual).
#include <vector>

#include "core/nmpc/ocp_nlp.hpp"

namespace wmr::nmpc {

// x_{k+1} = F(x_k, u_k): the discretisation of the continuity constraints.
State propagate(const State& x, const Control& u, double dt, int substeps);

// A dynamically consistent start: for tracking the roll-out of u_r(t + k dt), for parking
// the roll-out of a go-to-pose feedback; controls clamped into (21).
PrimalDual coldStart(const OcpSettings& s, const State& x0, const std::vector<RefPoint>& refs);

// Drops the first interval of `prev` and appends one at the end, driven by the reference
// control u_r; the multipliers of the appended interval repeat the last interval's.
PrimalDual shifted(const OcpSettings& s, const PrimalDual& prev, const std::vector<RefPoint>& refs);

}  // namespace wmr::nmpc
