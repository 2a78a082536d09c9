#include "app/cli/common.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "app/common/command_line.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/scenario/scenario_label.hpp"
#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "core/simulation/simulator.hpp"
#include "core/util/number_text.hpp"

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

namespace {

// The flag of one row, its older spelling beside it: "--time_limit,--time-limit".
void addRowFlag(CLI::App& verb, ParameterArgs& a, const settings::Parameter& p, const std::string& help,
                const std::string& group) {
  ParameterArgs::Flag& f = a.flags.emplace_back(ParameterArgs::Flag{&p});
  const std::string unit = p.unit.empty() ? "" : " " + std::string(p.unit);
  const std::string names = p.flag() + (p.alias.empty() ? "" : ",--" + std::string(p.alias));
  f.option = verb.add_option(names, f.value, help + ";\nin " + p.range.text() + unit)
                 ->type_name(p.integer ? "N" : p.unit == "s" ? "S" : "X")
                 ->group(group);
}

// The flag as a message names it: "--time_limit (--time-limit)".
std::string flagName(const settings::Parameter& p) {
  return p.flag() + (p.alias.empty() ? "" : " (--" + std::string(p.alias) + ")");
}

// The flags given, checked against their rows' ranges and set into s.
void assignFlags(const ParameterArgs& a, RunSettings& s) {
  for (const ParameterArgs::Flag& f : a.flags) {
    if (!f.option->count()) continue;
    const settings::Parameter& p = *f.parameter;
    if (!p.range.contains(f.value))
      throw UsageError(flagName(p) + " must be in " + p.range.text() +
                       (p.unit.empty() || p.integer ? "" : " " + std::string(p.unit)));
    if (p.integer && f.value != std::round(f.value)) throw UsageError(flagName(p) + " must be a whole number");
    if (auto why = p.whyNotFor(s.scenario)) throw UsageError(p.flag() + ": " + *why);
    // The run's size once every flag is in: a later --duration may make an earlier --dt fit.
    p.assign(s, f.value);
  }
}

}  // namespace

CLI::Option* ParameterArgs::option(std::string_view name) const {
  for (const Flag& f : flags)
    if (f.parameter->name == name) return f.option;
  throw std::logic_error("no flag of the parameter " + std::string(name));
}

void addSolverRowOptions(CLI::App& verb, ParameterArgs& a, const std::string& tolHelp) {
  for (const settings::Parameter& p : settings::parameters())
    if (p.section == settings::Section::Solver)
      addRowFlag(verb, a, p, p.name == "tolerance" ? tolHelp : std::string(p.help), "Solver");
}

void applySolverRows(const ParameterArgs& a, SolverSettings& o) {
  RunSettings rows;
  rows.solver = o;
  assignFlags(a, rows);
  o = rows.solver;
}

void addParameterOptions(CLI::App& verb, ParameterArgs& a, const std::string& durationHelp) {
  const std::string group = "Problem (each overrides the scenario's)";
  for (const settings::Parameter& p : settings::parameters())
    if (p.inFile() && p.section != settings::Section::Solver)  // the solver's rows: addSolverOptions
      addRowFlag(verb, a, p, p.name == "duration" ? durationHelp : std::string(p.help), group);
}

void applyParameters(const ParameterArgs& a, Scenario& s) {
  RunSettings settings;
  settings.scenario = std::move(s);
  assignFlags(a, settings);
  s = std::move(settings.scenario);
  if (!(s.duration >= s.dt)) throw UsageError("--duration must be at least one dt");
  if (auto e = limits::runSizeError(s)) throw UsageError("--duration, --dt, --N: " + *e);
}

std::optional<TerminalDesign> designFlag(const std::string& design, bool compare) {
  if (compare && design == "compare") return std::nullopt;
  const auto d = parseTerminalDesign(design);
  if (!d)
    throw UsageError("--design must be " + terminalDesignNames(compare ? ", " : " or ") +
                     (compare ? " or compare" : "") + ", got '" + design + "'");
  return d;
}

void addScenarioOptions(CLI::App& verb, ScenarioArgs& a, bool compare) {
  verb.add_option("--scenario", a.scenario, "catalogue name (see `scenarios`) or scenario file")
      ->type_name("NAME")
      ->required();
  if (compare)
    verb.add_option("--design", a.design,
                    terminalDesignNames() + " (default: the scenario's);\n"
                    "compare: equality and region in lock step, one step of\n"
                    "each at a time, metrics for both (not with --robot)")
        ->type_name("NAME");
  addParameterOptions(verb, a.parameters, "length of the run");
}

std::vector<Scenario> scenariosFrom(const ScenarioArgs& a, Scenario s) {
  bool compare = false;
  if (!a.design.empty()) {
    const auto design = designFlag(a.design, true);
    compare = !design;
    if (design) s.design = *design;
  }
  applyParameters(a.parameters, s);
  // A catalogue scenario that an override or an edited file changed is named as custom.
  s = labelledByContent(std::move(s));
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
  SolverSettings& o = a.solver;
  a.solverName = std::string(toString(o.solver));
  a.givenSolver = verb.add_option("--solver", a.solverName,
                  "the NLP solver: riccati, the structured Riccati interior\n"
                  "point method (default; reads --tolerance, --max_iterations,\n"
                  "--time_limit), or ipopt, the reference\n(" + cli::installedDocs() + "/performance.md)")
      ->type_name(joined(kSolverNameList, "|"));
  a.givenLinearSolver = verb.add_option("--linear-solver", o.ipopt.linearSolver,
                  "Ipopt's KKT solver (default " + std::string(kLinearSolvers[0]) + ")")
      ->type_name(joined(kLinearSolvers, "|"));
  a.givenRti = verb.add_flag("--rti", o.riccati.realTimeIteration,
                             "with --solver riccati: the real-time iteration, one Newton\n"
                             "step per sample prepared before the measurement, instead\n"
                             "of a converged solve\n(" + cli::installedDocs() + "/theory.md)");
  addSolverRowOptions(verb, a.rows, tolHelp);
  verb.add_option("--substeps", a.substeps, "RK4 substeps of the NMPC's model per dt (default 1)")
      ->type_name("N");
  a.givenIpoptOptions = verb.add_option("--ipopt-options", a.ipoptOptions,
                  "Ipopt options (\"name value\" lines) over core's;\n./ipopt.opt is never read")
      ->type_name("FILE");
  verb.add_option("--ipopt-print", o.ipopt.printLevel, "Ipopt's console output level (0-12, default 0)")
      ->type_name("N");
}

void addPacingOptions(CLI::App& verb, SolverArgs& a) {
  verb.add_flag("--paced", a.loop.paced, "pace the loop to the wall clock");
  verb.add_option("--speed", a.loop.speed, "with --paced: F times real time (default 1)")->type_name("F");
}

RunChoice runChoiceFrom(const SolverArgs& a, const std::optional<SolverSettings>& file) {
  RunChoice ro{.loop = a.loop, .solver = a.solver, .substeps = a.substeps};
  std::string ipoptOptions = a.ipoptOptions;
  if (file) {
    SolverSettings& o = ro.solver;
    if (!a.givenSolver->count()) o.solver = file->solver;
    if (!a.givenRti->count()) o.riccati.realTimeIteration = file->riccati.realTimeIteration;
    if (!a.givenLinearSolver->count()) o.ipopt.linearSolver = file->ipopt.linearSolver;
    o.tolerance = file->tolerance;  // the solver's rows: the flags given below override them
    o.maxIterations = file->maxIterations;
    o.timeLimit = file->timeLimit;
    if (!a.givenIpoptOptions->count()) ipoptOptions = file->ipopt.optionsFile;
  }
  // A paced run keeps a real-time schedule, and its solves the real-time limit.
  ro.solver.realTime = ro.loop.paced;
  if (!limits::kSpeed.contains(ro.loop.speed)) throw UsageError("--speed must be in " + limits::kSpeed.text());
  applySolverRows(a.rows, ro.solver);
  if (ro.solver.ipopt.printLevel < 0 || ro.solver.ipopt.printLevel > 12) throw UsageError("--ipopt-print must be in [0, 12]");
  if (a.givenSolver->count() || !file) {
    const auto kind = solverKind(a.solverName);
    if (!kind) throw UsageError("--solver must be " + joined(kSolverNameList, " or "));
    ro.solver.solver = *kind;
  }
  if (ro.solver.riccati.realTimeIteration && ro.solver.solver != SolverKind::Riccati)
    throw UsageError("--rti needs --solver riccati (the real-time iteration is the structured solver's)");
  if (!isLinearSolver(ro.solver.ipopt.linearSolver))
    throw UsageError("--linear-solver must be " + joined(kLinearSolvers, " or "));
  // Ipopt's own settings on the structured solver would be ignored without a word.
  if (ro.solver.solver != SolverKind::Ipopt) {
    if (a.givenLinearSolver->count()) throw UsageError("--linear-solver is Ipopt's: add --solver ipopt");
    if (a.givenIpoptOptions->count()) throw UsageError("--ipopt-options is Ipopt's: add --solver ipopt");
    if (a.solver.ipopt.printLevel != 0) throw UsageError("--ipopt-print is Ipopt's: add --solver ipopt");
  }
  if (!ipoptOptions.empty()) {
    try {
      nmpc::checkIpoptOptionsFile(ipoptOptions);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string(a.givenIpoptOptions->count() ? "--ipopt-options: "
                                                                 : "the scenario file's solver.ipopt_options: ") +
                       e.what());
    }
    ro.solver.ipopt.optionsFile = ipoptOptions;
  }
  if (!limits::kModelSubsteps.contains(ro.substeps))
    throw UsageError("--substeps must be in " + limits::kModelSubsteps.text());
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
  a.givenSeed = verb.add_option("--sim-seed", a.seed, "seed of the random effects (default 1)")->type_name("N")->group(group);
}

SimulatorOptions simulatorOptionsFrom(const SimulatorArgs& a, const std::optional<SimulatorOptions>& file) {
  SimulatorOptions o = file.value_or(a.options);
  o.noise = o.noise || a.options.noise;
  o.actuationDelay = o.actuationDelay || a.options.actuationDelay;
  o.accelerationLimits = o.accelerationLimits || a.options.accelerationLimits;
  o.slip = o.slip || a.options.slip;
  o.quantization = o.quantization || a.options.quantization;
  if (!limits::kSeed.contains(double(a.seed))) throw UsageError("--sim-seed must be in " + limits::kSeed.text());
  if (!file || a.givenSeed->count()) o.seed = static_cast<std::uint32_t>(a.seed);
  return o;
}

void addLinkOptions(CLI::App& verb, LinkArgs& a) {
  const std::string group = "Link (" + cli::installedDocs() + "/robot.md, \"Timing of the link\")";
  verb.add_option("--grid", a.grid,
                  "with --robot: step every dt of wall clock (wall) or on the\n"
                  "k-th new SIP, k = round(dt / SIP period) (packets; default)")
      ->type_name("wall|packets")
      ->check(CLI::IsMember({"wall", "packets"}).description(""))
      ->group(group);
  verb.add_option("--predict-delay", a.delay,
                  "plan from the pose predicted S seconds (0-2) ahead, when the\n"
                  "command takes effect (0 = off); auto: measure it on the robot\n"
                  "first; peer: the plant's own (pioneer-emu 0, MobileSim/AMRISim\n"
                  "0.15, a robot 0.1, the simulator dt with --sim-delay, else 0);\n"
                  "default: peer with --robot, 0 on the simulator")
      ->type_name("S|auto|peer")
      ->group(group);
  verb.add_option("--pose-age", a.poseAge, "carry the pose over its age (default on with --robot)")
      ->type_name("on|off")
      ->check(CLI::IsMember({"on", "off"}).description(""))
      ->group(group);
  verb.add_option("--round-commands", a.roundCommands,
                  "round commands to whole mm/s and deg/s before recording and\n"
                  "prediction, as the robot does (default on with --robot)")
      ->type_name("on|off")
      ->check(CLI::IsMember({"on", "off"}).description(""))
      ->group(group);
}

LinkSettings linkSettingsFrom(const LinkArgs& a, bool robot) {
  LinkSettings l;
  l.packetGrid = robot && a.grid == "packets";
  l.link.poseAge = a.poseAge.empty() ? robot : a.poseAge == "on";
  l.link.roundCommands = a.roundCommands.empty() ? robot : a.roundCommands == "on";
  if (a.delay.empty()) {
    l.link.delay = robot ? -1.0 : 0.0;  // the peer's default; the simulator's is off
  } else if (a.delay == "peer") {
    l.link.delay = -1.0;
  } else if (a.delay == "auto") {
    if (!robot) throw UsageError("--predict-delay auto measures a robot's delay: it needs --robot");
    l.measureDelay = true;
  } else {
    double d = 0.0;
    const char* end = a.delay.data() + a.delay.size();
    const auto r = std::from_chars(a.delay.data(), end, d);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(d) || d < 0.0 || d > 2.0)
      throw UsageError("--predict-delay must be a number of seconds in 0..2, or auto (not '" + a.delay + "')");
    l.link.delay = d;
  }
  return l;
}

std::string describeLink(const LinkSettings& l, bool robot, double delay) {
  if (!robot && !l.link.any()) return {};
  std::ostringstream os;
  os << "grid " << (robot ? (l.packetGrid ? "packets" : "wall-clock") : "simulated") << ", delay "
     << fixedText(delay, 3) << " s" << (l.measureDelay ? " (measured)" : "") << ", pose age "
     << (l.link.poseAge ? "on" : "off") << ", rounding " << (l.link.roundCommands ? "on" : "off");
  return os.str();
}

std::unique_ptr<Plant> makePlant(const std::string& robot, const Scenario& s, const SimulatorOptions& o,
                                 bool packetGrid) {
  if (!robot.empty()) {
    try {
      pioneer::PioneerPlantOptions po;
      po.grid = packetGrid ? pioneer::ControlGrid::Packets : pioneer::ControlGrid::WallClock;
      return pioneer::makePioneerPlant(robot, s.bounds, po);
    } catch (const std::exception& e) {
      throw UsageError(std::string("--robot: ") + e.what());
    }
  }
  return std::make_unique<Simulator>(o);
}

void printMetrics(std::ostream& os, const Scenario& s, const RunOutcome& out, const RunMetrics& m,
                  const SolverSettings& solver) {
  // Through fixedText and millisecondsText (core/util/number_text.hpp): no "-0.0", and a
  // solve time of microseconds keeps its digits.
  const auto f = [](double v, int decimals) { return fixedText(v, decimals); };
  const auto ms = [](double v) { return millisecondsText(v); };
  os << s.name << " / " << toString(s.design) << ": " << describeOutcome(out) << ", " << m.steps
     << " steps\n"
     << "  final error x_e: " << f(m.finalError(0) * 1000, 1) << " mm, "
     << f(m.finalError(1) * 1000, 1) << " mm, " << f(m.finalError(2), 4) << " rad\n"
     << "  final velocity: v " << f(m.finalVelocity(0), 4) << " m/s, omega " << f(m.finalVelocity(1), 4)
     << (out.realTimePlant ? " rad/s (the robot's last report)\n" : " rad/s\n")
     << "  C per step: mean " << ms(m.solveMs.mean) << " ms, median "
     << ms(m.solveMs.median) << " ms, p95 " << ms(m.solveMs.p95) << " ms, max " << ms(m.solveMs.max)
     << " ms; iterations median " << f(m.iterations.median, 3) << "\n"
     << "  gamma = sum ||u||^2 dt = " << f(m.gamma, 3) << "\n"
     << "  deadline misses " << m.deadlineMisses << ", solver failures " << m.failures
     << ", controls inside (21): " << (m.controlsInsideBounds ? "yes" : "NO") << "\n";
  if (out.realTimePlant)
    os << "  last command sent: v " << f(out.lastCommand(0), 4) << " m/s, omega "
       << f(out.lastCommand(1), 4) << " rad/s\n";
  if (const std::string w = failureWarning(m); !w.empty()) os << "  WARNING: " << w << "\n";
  if (solver.dependsOnMachine())
    os << "  solves limited to " << f(solver.wallClockLimit(s.dt) * 1000.0, 1)
       << " ms of wall clock: the control depends on the machine's speed and load\n";
  else
    os << "  solves limited by iterations (" << solver.maxIterations
       << "), not the clock: the same control on every machine\n";
  if (m.tracking)
    os << "  settling time " << f(m.settlingTime, 1) << " s; after it: position "
       << f(m.positionBand * 1000, 1) << " mm, orientation " << f(m.orientationBand, 4) << " rad\n";
}

}  // namespace wmr::cli
