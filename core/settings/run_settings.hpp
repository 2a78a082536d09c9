#pragma once
// One run's settings as one value: the problem (the scenario: reference, start, duration,
// design, dt, N, Q and R of (13), alpha and beta of (15), the bounds (21)), how it is solved
// and how the embedded simulator behaves. The Controller panel and the CLI's flags fill one,
// a study's grid point is one, the log records one whole (run_metadata.hpp), and the table of
// parameters (parameter.hpp) reads and writes its members by name.
#include "core/scenario/scenario.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr {

struct RunSettings {
  Scenario scenario{};
  SolverSettings solver{};
  SimulatorOptions simulator{};
  int substeps = 1;  // RK4 substeps of the NMPC's model per dt
};

}  // namespace wmr
