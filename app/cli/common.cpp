#include "app/cli/common.hpp"

#include <CLI/CLI.hpp>
#include <iomanip>

#include "core/nmpc/solver_options.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_io.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::cli {

namespace {

// "ipopt|riccati" and "ipopt or riccati" from core's one list of names.
template <class Names>
std::string joined(const Names& names, const std::string& separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + std::string(n);
  return out;
}

}  // namespace

void addScenarioOptions(CLI::App& verb, ScenarioArgs& a, bool compare) {
  verb.add_option("--scenario", a.scenario, "catalogue name (see `scenarios`) or scenario file")
      ->type_name("NAME")
      ->required();
  if (compare)
    verb.add_option("--design", a.design,
                    "equality, region or none (default: the scenario's);\n"
                    "compare: equality and region in lock step, one step of\n"
                    "each at a time, metrics for both (not with --robot)")
        ->type_name("NAME");
  a.givenN = verb.add_option("--N", a.N, "horizon, overrides the scenario's")->type_name("N");
  a.givenDt = verb.add_option("--dt", a.dt, "sampling time, overrides the scenario's")->type_name("S");
  a.givenDuration = verb.add_option("--duration", a.duration, "length of the run, overrides the scenario's")
                        ->type_name("S");
}

std::vector<Scenario> scenariosFrom(const ScenarioArgs& a) {
  Scenario s = resolveScenario(a.scenario);
  const bool compare = a.design == "compare";
  if (!a.design.empty() && !compare) {
    const auto design = parseTerminalDesign(a.design);
    if (!design)
      throw UsageError("--design must be equality, region, none or compare, got '" + a.design + "'");
    s.design = *design;
  }
  if (a.givenN->count()) s.N = a.N;
  if (!limits::kN.contains(s.N)) throw UsageError("--N must be in " + limits::kN.text());
  if (a.givenDt->count()) s.dt = a.dt;
  if (!limits::kDt.contains(s.dt)) throw UsageError("--dt must be in " + limits::kDt.text() + " s");
  if (a.givenDuration->count()) s.duration = a.duration;
  if (!limits::kDuration.contains(s.duration))
    throw UsageError("--duration must be in " + limits::kDuration.text() + " s");
  if (!(s.duration >= s.dt)) throw UsageError("--duration must be at least one dt");
  if (auto e = limits::runSizeError(s)) throw UsageError("--duration, --dt, --N: " + *e);
  if (!compare) return {s};
  // The GUI's compare mode: the two stabilizing designs of the paper side by side.
  std::vector<Scenario> lanes;
  for (const TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region}) {
    lanes.push_back(s);
    lanes.back().design = d;
  }
  return lanes;
}

void addSolverOptions(CLI::App& verb, SolverArgs& a, const std::string& tolHelp) {
  SolverOptions& o = a.run.solver;
  verb.add_option("--solver", o.solver,
                  "the NLP solver: " + std::string(kSolvers[0]) +
                      " (default) or the structured Riccati interior\n"
                      "point method (reads --tol, --max-iter, --time-limit;\n"
                      "the Ipopt options do not apply)")
      ->type_name(joined(kSolvers, "|"));
  verb.add_option("--linear-solver", o.linearSolver,
                  "Ipopt's KKT solver (default " + std::string(kLinearSolvers[0]) + ")")
      ->type_name(joined(kLinearSolvers, "|"));
  a.givenTol = verb.add_option("--tol", o.tolerance, tolHelp)->type_name("X");
  verb.add_option("--max-iter", o.maxIterations, "iterations per solve (default 100)")->type_name("N");
  verb.add_option("--substeps", a.run.substeps, "RK4 substeps of the NMPC's model per dt (default 1)")
      ->type_name("N");
  verb.add_option("--time-limit", o.timeLimit, "wall-clock limit per solve (default 0: 80 % of dt)")
      ->type_name("S");
  verb.add_option("--ipopt-options", a.ipoptOptions,
                  "Ipopt options (\"name value\" lines) over core's;\n./ipopt.opt is never read")
      ->type_name("FILE");
  verb.add_option("--ipopt-print", o.printLevel, "Ipopt's console output level (0-12, default 0)")
      ->type_name("N");
}

void addPacingOptions(CLI::App& verb, SolverArgs& a) {
  verb.add_flag("--paced", a.run.paced, "pace the loop to the wall clock");
  verb.add_option("--speed", a.run.speed, "with --paced: F times real time (default 1)")->type_name("F");
}

RunOptions runOptionsFrom(const SolverArgs& a) {
  RunOptions ro = a.run;
  if (!limits::kSpeed.contains(ro.speed)) throw UsageError("--speed must be in " + limits::kSpeed.text());
  if (!(ro.solver.tolerance > 0.0)) throw UsageError("--tol must be > 0");
  if (ro.solver.maxIterations < 1) throw UsageError("--max-iter must be >= 1");
  if (ro.solver.printLevel < 0 || ro.solver.printLevel > 12) throw UsageError("--ipopt-print must be in [0, 12]");
  if (!limits::kTimeLimit.contains(ro.solver.timeLimit))
    throw UsageError("--time-limit must be in " + limits::kTimeLimit.text() + " s (0: 80 % of dt)");
  if (!isSolver(ro.solver.solver)) throw UsageError("--solver must be " + joined(kSolvers, " or "));
  if (!isLinearSolver(ro.solver.linearSolver))
    throw UsageError("--linear-solver must be " + joined(kLinearSolvers, " or "));
  if (!a.ipoptOptions.empty()) {
    try {
      nmpc::checkIpoptOptionsFile(a.ipoptOptions);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--ipopt-options: ") + e.what());
    }
    ro.solver.ipoptOptionsFile = a.ipoptOptions;
  }
  if (ro.substeps < 1 || ro.substeps > 100) throw UsageError("--substeps must be in [1, 100]");
  return ro;
}

void addSimulatorOptions(CLI::App& verb, SimulatorArgs& a) {
  SimulatorOptions& o = a.options;
  const std::string group = "Simulator (not with --robot)";
  verb.add_flag("--sim-noise", o.noise, "measurement noise (5 mm, 0.005 rad)")->group(group);
  verb.add_flag("--sim-delay", o.actuationDelay, "one-step actuation delay")->group(group);
  verb.add_flag("--sim-accel", o.accelerationLimits,
                "Pioneer 3-AT acceleration limits (0.3 m/s^2, 100 deg/s^2)")
      ->group(group);
  verb.add_flag("--sim-slip", o.slip, "wheel slip (95 % of v, 90 % of omega achieved)")->group(group);
  verb.add_flag("--sim-quantize", o.quantization, "commands in whole mm/s and whole deg/s")->group(group);
  verb.add_option("--sim-seed", a.seed, "seed of the random effects (default 1)")->type_name("N")->group(group);
}

SimulatorOptions simulatorOptionsFrom(const SimulatorArgs& a) {
  SimulatorOptions o = a.options;
  if (a.seed < 0 || a.seed > 4294967295LL) throw UsageError("--sim-seed must be in [0, 4294967295]");
  o.seed = static_cast<std::uint32_t>(a.seed);
  return o;
}

std::unique_ptr<Plant> makePlant(const std::string& robot, const Scenario& s, const SimulatorOptions& o) {
  if (!robot.empty()) {
    try {
      return pioneer::makePioneerPlant(robot, s.bounds);
    } catch (const std::exception& e) {
      throw UsageError(std::string("--robot: ") + e.what());
    }
  }
  return std::make_unique<Simulator>(o);
}

void printMetrics(std::ostream& os, const Scenario& s, const RunOutcome& out, const RunMetrics& m) {
  os << std::fixed;
  os << s.name << " / " << toString(s.design) << ": " << toString(out.end)
     << (out.message.empty() ? "" : " (" + out.message + ")") << ", " << m.steps << " steps\n"
     << std::setprecision(1) << "  final error x_e: " << m.finalError(0) * 1000 << " mm, "
     << m.finalError(1) * 1000 << " mm, " << std::setprecision(4) << m.finalError(2) << " rad\n"
     << "  final velocity: v " << m.finalVelocity(0) << " m/s, omega " << m.finalVelocity(1)
     << " rad/s\n"
     << std::setprecision(3) << "  C per step: mean " << m.solveMs.mean << " ms, median "
     << m.solveMs.median << " ms, p95 " << m.solveMs.p95 << " ms, max " << m.solveMs.max
     << " ms; iterations median " << m.iterations.median << "\n"
     << "  gamma = sum ||u||^2 dt = " << m.gamma << "\n"
     << "  deadline misses " << m.deadlineMisses << ", solver failures " << m.failures
     << ", controls inside (21): " << (m.controlsInsideBounds ? "yes" : "NO") << "\n";
  if (const std::string w = failureWarning(m); !w.empty()) os << "  WARNING: " << w << "\n";
  if (m.tracking)
    os << "  settling time " << std::setprecision(1) << m.settlingTime << " s; after it: position "
       << std::setprecision(1) << m.positionBand * 1000 << " mm, orientation "
       << std::setprecision(4) << m.orientationBand << " rad\n";
  os.unsetf(std::ios::floatfield);
}

}  // namespace wmr::cli
