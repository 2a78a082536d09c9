#pragma once
// Options shared by the verbs that run closed loops (run, reproduce, bench): each group is
// defined once on a verb's CLI11 subcommand (help, man page and parser from one place) and
// checked once after parsing, with the flag named in every message.
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "app/common/command_line.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/plant.hpp"
#include "core/simulation/simulator_options.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace wmr::cli {

// --scenario NAME|FILE with --design, --N, --dt, --duration overrides.
struct ScenarioArgs {
  std::string scenario, design;
  int N = 0;
  double dt = 0.0, duration = 0.0;
  CLI::Option *givenN = nullptr, *givenDt = nullptr, *givenDuration = nullptr;
};
// `compare`: --design also takes compare (run's lock step of equality and region).
void addScenarioOptions(CLI::App& verb, ScenarioArgs& a, bool compare);
// One scenario, or two with --design compare (equality, then region), which run as two
// lanes in lock step.
std::vector<Scenario> scenariosFrom(const ScenarioArgs& a);

// The solver's settings: --solver, --linear-solver, --tol, --max-iter, --substeps,
// --time-limit, --ipopt-options, --ipopt-print; with pacing, --paced and --speed.
struct SolverArgs {
  RunOptions run;
  std::string ipoptOptions;
  CLI::Option* givenTol = nullptr;
};
void addSolverOptions(CLI::App& verb, SolverArgs& a, const std::string& tolHelp);
void addPacingOptions(CLI::App& verb, SolverArgs& a);
// The settings checked; an Ipopt options file is read now, so that a typo in it stops the
// run before its first step.
RunOptions runOptionsFrom(const SolverArgs& a);

// --sim-noise, --sim-delay, --sim-accel, --sim-slip, --sim-quantize, --sim-seed
struct SimulatorArgs {
  SimulatorOptions options;
  long long seed = 1;
};
void addSimulatorOptions(CLI::App& verb, SimulatorArgs& a);
SimulatorOptions simulatorOptionsFrom(const SimulatorArgs& a);

// The embedded simulator, or the robot at `robot` (tcp:HOST:PORT | serial:DEV[:BAUD]).
std::unique_ptr<Plant> makePlant(const std::string& robot, const Scenario& s, const SimulatorOptions& o);

void printMetrics(std::ostream& os, const Scenario& s, const RunOutcome& out, const RunMetrics& m);

}  // namespace wmr::cli
