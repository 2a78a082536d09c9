#pragma once
// Starting points of the NLP: cold (a roll-out of the reference controls) or warm (the
// previous solution shifted by one interval, primal and dual).
#include <vector>

#include "core/nmpc/ocp_nlp.hpp"

namespace wmr::nmpc {

// A dynamically consistent start: for tracking the roll-out of u_r(t + k dt), for parking
// the roll-out of a go-to-pose feedback; controls clamped into (21).
PrimalDual coldStart(const Ocp& ocp, const State& x0, const std::vector<ReferenceSample>& refs);

// Drops the first interval of `prev` and appends one at the end, driven by the reference
// control u_r; the multipliers of the appended interval repeat the last interval's.
PrimalDual shifted(const Ocp& ocp, const PrimalDual& prev,
                   const std::vector<ReferenceSample>& refs);

}  // namespace wmr::nmpc
