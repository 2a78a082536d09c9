#pragma once
// A scenario file as the app saves it: the scenario, and how its run is solved and simulated.
// Every program opens these files: the sections "solver" and "simulator" are optional (the
// catalogue's files and hand-written ones leave them out), and a program that gets a file
// with them starts from its settings (docs/scenario-format.md). Their values are checked
// against the same limits (limits.hpp) as the app's fields and the CLI's flags, so that
// what one of them saves the others open.
#include <optional>
#include <string>

#include "core/settings/solver_settings.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr {

struct ScenarioDocument {
  Scenario scenario;
  // The solver's settings that the app's Controller panel holds: solver, realTimeIteration, linearSolver,
  // tolerance, maxIterations, timeLimit, ipoptOptionsFile (the rest keep their defaults).
  std::optional<SolverSettings> solver;
  std::optional<SimulatorOptions> simulator;
};

// Throw ScenarioError with the member's JSON path ("solver.tolerance") and the reason.
ScenarioDocument scenarioDocumentFromJson(const std::string& text);
std::string scenarioDocumentToJson(const ScenarioDocument& d);

ScenarioDocument loadScenarioDocument(const std::string& path);
void saveScenarioDocument(const ScenarioDocument& d, const std::string& path);

// A catalogue name (the scenario, no settings) or the path of a scenario file.
ScenarioDocument resolveScenarioDocument(const std::string& nameOrPath);

}  // namespace wmr
