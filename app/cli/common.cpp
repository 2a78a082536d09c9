#include "app/cli/common.hpp"

#include <iomanip>

#include "core/nmpc/solver_options.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_io.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::cli {

const char* const kSimulatorHelp =
    "      --sim-noise        measurement noise (5 mm, 0.005 rad)\n"
    "      --sim-delay        one-step actuation delay\n"
    "      --sim-accel        Pioneer 3-AT acceleration limits (0.3 m/s^2, 100 deg/s^2)\n"
    "      --sim-slip         wheel slip (95 % of v, 90 % of omega achieved)\n"
    "      --sim-quantize     commands in whole mm/s and whole deg/s\n"
    "      --sim-seed N       seed of the random effects (default 1)\n";

std::set<std::string> withSimulatorOptions(std::set<std::string> valued) {
  valued.insert("sim-seed");
  return valued;
}

std::set<std::string> withSimulatorFlags(std::set<std::string> flags) {
  for (const char* f : {"sim-noise", "sim-delay", "sim-accel", "sim-slip", "sim-quantize"})
    flags.insert(f);
  return flags;
}

SimulatorOptions simulatorOptionsFromArgs(const Args& args) {
  SimulatorOptions o;
  o.noise = args.flag("sim-noise");
  o.actuationDelay = args.flag("sim-delay");
  o.accelerationLimits = args.flag("sim-accel");
  o.slip = args.flag("sim-slip");
  o.quantization = args.flag("sim-quantize");
  const int seed = args.integer("sim-seed", 1);
  if (seed < 0) throw UsageError("--sim-seed must be >= 0");
  o.seed = static_cast<std::uint32_t>(seed);
  return o;
}

std::vector<Scenario> scenariosFromArgs(const Args& args) {
  Scenario s = resolveScenario(args.require("scenario"));
  const bool compare = args.value("design") == "compare";
  if (auto d = args.value("design"); d && !compare) {
    const auto design = parseTerminalDesign(*d);
    if (!design)
      throw UsageError("--design must be equality, region, none or compare, got '" + *d + "'");
    s.design = *design;
  }
  s.N = args.integer("N", s.N);
  if (!limits::kN.contains(s.N)) throw UsageError("--N must be in " + limits::kN.text());
  s.dt = args.number("dt", s.dt);
  if (!limits::kDt.contains(s.dt)) throw UsageError("--dt must be in " + limits::kDt.text() + " s");
  s.duration = args.number("duration", s.duration);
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

RunOptions runOptionsFromArgs(const Args& args) {
  RunOptions ro;
  ro.paced = args.flag("paced");
  ro.speed = args.number("speed", 1.0);
  if (!limits::kSpeed.contains(ro.speed)) throw UsageError("--speed must be in " + limits::kSpeed.text());
  ro.solver.tolerance = args.number("tol", ro.solver.tolerance);
  if (!(ro.solver.tolerance > 0.0)) throw UsageError("--tol must be > 0");
  ro.solver.maxIterations = args.integer("max-iter", ro.solver.maxIterations);
  if (ro.solver.maxIterations < 1) throw UsageError("--max-iter must be >= 1");
  ro.solver.printLevel = args.integer("ipopt-print", 0);
  if (ro.solver.printLevel < 0 || ro.solver.printLevel > 12) throw UsageError("--ipopt-print must be in [0, 12]");
  ro.solver.timeLimit = args.number("time-limit", ro.solver.timeLimit);
  if (!limits::kTimeLimit.contains(ro.solver.timeLimit))
    throw UsageError("--time-limit must be in " + limits::kTimeLimit.text() + " s (0: 80 % of dt)");
  ro.solver.solver = args.value("solver").value_or(ro.solver.solver);
  if (!isSolver(ro.solver.solver)) throw UsageError("--solver must be ipopt or riccati");
  ro.solver.linearSolver = args.value("linear-solver").value_or(ro.solver.linearSolver);
  if (!isLinearSolver(ro.solver.linearSolver))
    throw UsageError("--linear-solver must be ldl or mumps");
  if (auto file = args.value("ipopt-options")) {
    // Checked now, so that a typo in the file stops the run before its first step.
    try {
      nmpc::checkIpoptOptionsFile(*file);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--ipopt-options: ") + e.what());
    }
    ro.solver.ipoptOptionsFile = *file;
  }
  ro.substeps = args.integer("substeps", 1);
  if (ro.substeps < 1 || ro.substeps > 100) throw UsageError("--substeps must be in [1, 100]");
  return ro;
}

std::unique_ptr<Plant> makePlant(const Args& args, const Scenario& s, const SimulatorOptions& o) {
  if (auto robot = args.value("robot")) {
    try {
      return pioneer::makePioneerPlant(*robot, s.bounds);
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
