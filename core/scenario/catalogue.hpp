#pragma once
// The paper's experiments (section IV) with the paper's parameters.
#include <optional>
#include <string>
#include <vector>

#include "core/scenario/scenario.hpp"

namespace wmr {

// forward-0, forward-90, forward-180, forward-270, parallel-0 ... parallel-270, circle, eight.
const std::vector<Scenario>& paperScenarios();
std::optional<Scenario> findScenario(const std::string& name);

// The paper's two parameter sets, for editors that start from them.
Scenario paperParking(bool forward, int thetaDegrees);
Scenario paperTracking(ReferenceKind kind);

}  // namespace wmr
