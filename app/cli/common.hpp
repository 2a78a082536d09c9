#pragma once
// Options shared by the verbs that run closed loops (run, reproduce, bench): each group is
// defined once on a verb's CLI11 subcommand (help, man page and parser from one place) and
// checked once after parsing, with the flag named in every message.
#include <deque>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/common/command_line.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/plant.hpp"
#include "core/simulation/simulator_options.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace wmr::settings {
struct Parameter;
}

namespace wmr::cli {

// One flag per parameter of the table that a scenario file holds (core/settings/parameter.hpp:
// --N, --dt, --q11, ..., --v_min, ..., --start_x, --x_r, --duration, and any registered one),
// each overriding the scenario's (run and sweep); the help, the type and the range come
// from the table.
struct ParameterArgs {
  struct Flag {
    const settings::Parameter* parameter;
    double value = 0.0;
    CLI::Option* option = nullptr;
  };
  std::deque<Flag> flags;  // CLI11 holds the addresses of the values
  CLI::Option* option(std::string_view name) const;  // the flag of that row
};
// The solver's rows of the table (tolerance, max_iterations, time_limit) as flags, each with
// its older spelling (--tol, --max-iter, --time-limit); `tolHelp` says the verb's default.
void addSolverRowOptions(CLI::App& verb, ParameterArgs& a, const std::string& tolHelp);
// The flags given, checked against their rows, set into o.
void applySolverRows(const ParameterArgs& a, SolverSettings& o);
void addParameterOptions(CLI::App& verb, ParameterArgs& a, const std::string& durationHelp);
// The flags given, applied to `s` and checked against the table with the flag named, together
// with the size of the run.
void applyParameters(const ParameterArgs& a, Scenario& s);
// --design: equality, region or none (its design), or, where `compare` allows it, compare
// (nothing: both stabilizing designs); empty keeps the scenario's.
std::optional<TerminalDesign> designFlag(const std::string& design, bool compare);

// --scenario NAME|FILE with --design and the parameters' overrides.
struct ScenarioArgs {
  std::string scenario, design;
  ParameterArgs parameters;
};
// `compare`: --design also takes compare (run's lock step of equality and region).
void addScenarioOptions(CLI::App& verb, ScenarioArgs& a, bool compare);
// One scenario, or two with --design compare (equality, then region), which run as two
// lanes in lock step; `s` with the overrides applied.
std::vector<Scenario> scenariosFrom(const ScenarioArgs& a, Scenario s);

// The solver's settings: --solver, --linear-solver, --tolerance, --max_iterations, --substeps,
// --time_limit, --ipopt-options, --ipopt-print; with pacing, --paced and --speed.
struct SolverArgs {
  RunOptions loop;        // --paced, --speed
  SolverSettings solver;  // --linear-solver, --rti, --ipopt-print, and the rows' defaults
  ParameterArgs rows;     // --tolerance, --max_iterations, --time_limit (the table's solver rows)
  int substeps = 1;       // --substeps
  std::string ipoptOptions;
  std::string solverName{toString(SolverKind::Riccati)};  // --solver, a name of kSolverNames
  CLI::Option *givenSolver = nullptr, *givenRti = nullptr, *givenLinearSolver = nullptr,
              *givenIpoptOptions = nullptr;
};
void addSolverOptions(CLI::App& verb, SolverArgs& a, const std::string& tolHelp);
void addPacingOptions(CLI::App& verb, SolverArgs& a);
// The settings checked; an Ipopt options file is read now, so that a typo in it stops the
// run before its first step. `file`: a scenario file's solver settings, which the flags
// that were given override.
struct RunChoice {
  RunOptions loop;  // the loop's pacing
  SolverSettings solver;
  int substeps = 1;
  // A lane's settings, whole: `s` solved as chosen, on a simulator with `simulator`'s effects
  // (the default: none, as on a robot, whose log has no simulator section).
  RunSettings lane(Scenario s, const SimulatorOptions& simulator = {}) const {
    return RunSettings{.scenario = std::move(s), .solver = solver, .simulator = simulator, .substeps = substeps};
  }
};
RunChoice runChoiceFrom(const SolverArgs& a, const std::optional<SolverSettings>& file = std::nullopt);

// --sim-noise, --sim-delay, --sim-accel, --sim-slip, --sim-quantize, --sim-seed
struct SimulatorArgs {
  SimulatorOptions options;
  long long seed = 1;
  CLI::Option* givenSeed = nullptr;
};
void addSimulatorOptions(CLI::App& verb, SimulatorArgs& a);
// `file`: a scenario file's simulator settings; the effects switched on by flags are added
// to its, and --sim-seed replaces its seed.
SimulatorOptions simulatorOptionsFrom(const SimulatorArgs& a,
                                      const std::optional<SimulatorOptions>& file = std::nullopt);

// --grid, --predict-delay, --pose-age, --round-commands: what the loop knows of the link
// (docs/robot.md, "Timing of the link"). On a robot all on by default (the peer's delay);
// on the simulator off, so that its runs stay what they were, unless given.
struct LinkArgs {
  std::string grid = "packets", delay, poseAge, roundCommands;
};
void addLinkOptions(CLI::App& verb, LinkArgs& a);
// The options checked for a run on a robot (`robot`) or on the simulator. measureDelay:
// --predict-delay auto, to be measured on the robot before the run.
struct LinkSettings {
  LinkOptions link;
  bool packetGrid = false;
  bool measureDelay = false;
};
LinkSettings linkSettingsFrom(const LinkArgs& a, bool robot);
// The line the log's metadata keeps ("link"), with the delay the run used.
std::string describeLink(const LinkSettings& l, bool robot, double delay);

// The embedded simulator, or the robot at `robot` (tcp:HOST:PORT | serial:DEV[:BAUD]).
std::unique_ptr<Plant> makePlant(const std::string& robot, const Scenario& s, const SimulatorOptions& o,
                                 bool packetGrid = false);

void printMetrics(std::ostream& os, const Scenario& s, const RunOutcome& out, const RunMetrics& m,
                  const SolverSettings& solver);

}  // namespace wmr::cli
