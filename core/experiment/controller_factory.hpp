#pragma once
// From a scenario to the controller that runs it: the one place that reads a scenario's
// controller settings, so that the CLI, the app, the studies and the tests build the same one.
#include <memory>

#include "core/control/controller.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/ocp/ocp.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr {

// The optimal control problem (6)-(7) that the scenario's design, dt, N, Q, R and (21) pose.
OcpSettings ocpSettings(const Scenario& s, int substeps = 1);

// The NMPC for the scenario on the solver the settings choose, with that solver's own
// settings. Throws std::invalid_argument for settings no solver can take (N < 1, an unknown
// KKT solver).
std::unique_ptr<Controller> makeController(const Scenario& s, const SolverSettings& settings,
                                           int substeps = 1);

}  // namespace wmr
