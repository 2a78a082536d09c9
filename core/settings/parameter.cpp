#include "core/settings/parameter.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/settings/run_settings.hpp"

namespace wmr::settings {

namespace {

// The Pioneer's default ratio of angular to linear acceleration limit (SimulatorOptions):
// sweeping "the acceleration limit" scales both, so the robot stays the same robot.
constexpr double kAngularPerLinear = 1.74533 / 0.3;

// The delay is an effect on or off. The linear acceleration stops at 10 m/s^2, so that the
// angular one it scales stays inside limits::kAcceleration too.
constexpr limits::Range kDelayRange{0.0, 1.0};
constexpr limits::Range kAccelRange{0.0, 10.0, true};

using S = Section;
using R = RunSettings;

// Each row's get and set are captureless lambdas, which become its plain function pointers.
std::deque<Parameter> builtIn() {
  std::deque<Parameter> t = {
      // The horizon (7): T = N dt.
      {.name = "dt", .section = S::Controller, .unit = "s", .range = limits::kDt,
       .help = "the controller's step, the discretisation of (7)",
       .get = [](const R& s) { return s.scenario.dt; }, .set = [](R& s, double v) { s.scenario.dt = v; },
       .sizesRun = true},
      {.name = "N", .section = S::Controller, .unit = "steps", .range = limits::kN,
       .help = "prediction steps; the horizon is T = N dt (7)",
       .get = [](const R& s) -> double { return s.scenario.N; },
       .set = [](R& s, double v) { s.scenario.N = int(std::lround(v)); },
       .integer = true, .sizesRun = true},
      // Q = diag(q11, q22, q33), R = diag(r11, r22) of (13).
      {.name = "q11", .section = S::Controller, .range = limits::kWeight,
       .help = "Q = diag(q11, q22, q33) of the stage cost (13): the weight on x_e; enters (17a)",
       .get = [](const R& s) { return s.scenario.weights.q11; },
       .set = [](R& s, double v) { s.scenario.weights.q11 = v; }, .conditions = true},
      {.name = "q22", .section = S::Controller, .range = limits::kWeight,
       .help = "Q's weight on y_e (13); enters (17a)",
       .get = [](const R& s) { return s.scenario.weights.q22; },
       .set = [](R& s, double v) { s.scenario.weights.q22 = v; }, .conditions = true},
      {.name = "q33", .section = S::Controller, .range = limits::kWeight,
       .help = "Q's weight on theta_e (13); enters (17b)",
       .get = [](const R& s) { return s.scenario.weights.q33; },
       .set = [](R& s, double v) { s.scenario.weights.q33 = v; }, .conditions = true},
      {.name = "r11", .section = S::Controller, .range = limits::kWeight,
       .help = "R = diag(r11, r22) of the stage cost (13): the weight on v_e; enters (17a)",
       .get = [](const R& s) { return s.scenario.weights.r11; },
       .set = [](R& s, double v) { s.scenario.weights.r11 = v; }, .conditions = true},
      {.name = "r22", .section = S::Controller, .range = limits::kWeight,
       .help = "R's weight on omega_e (13); enters (17b)",
       .get = [](const R& s) { return s.scenario.weights.r22; },
       .set = [](R& s, double v) { s.scenario.weights.r22 = v; }, .conditions = true},
      // The terminal controller's gains (15); they never enter the optimisation.
      {.name = "alpha", .section = S::Controller, .range = limits::kGain,
       .help = "gain of the terminal controller u1 = -alpha x_eT (15); (17a) needs alpha - q11 - r11 alpha^2 >= q22",
       .get = [](const R& s) { return s.scenario.gains.alpha; },
       .set = [](R& s, double v) { s.scenario.gains.alpha = v; }, .conditions = true},
      {.name = "beta", .section = S::Controller, .range = limits::kGain,
       .help = "gain of the terminal controller u2 = -beta theta_eT (15); (17b) needs beta - q33 - r22 beta^2 >= 0",
       .get = [](const R& s) { return s.scenario.gains.beta; },
       .set = [](R& s, double v) { s.scenario.gains.beta = v; }, .conditions = true},
      // The parking goal x_r and the start pose.
      {.name = "theta_r", .section = S::Goal, .unit = "rad", .range = limits::kAngle,
       .help = "the parking goal's heading", .get = [](const R& s) { return s.scenario.reference.goal.theta; },
       .set = [](R& s, double v) { s.scenario.reference.goal.theta = v; }, .key = "theta",
       .alias = "goal_theta"},
      {.name = "x_r", .section = S::Goal, .unit = "m", .range = limits::kPosition,
       .help = "the parking goal's x", .get = [](const R& s) { return s.scenario.reference.goal.x; },
       .set = [](R& s, double v) { s.scenario.reference.goal.x = v; }, .key = "x", .alias = "goal_x"},
      {.name = "y_r", .section = S::Goal, .unit = "m", .range = limits::kPosition,
       .help = "the parking goal's y", .get = [](const R& s) { return s.scenario.reference.goal.y; },
       .set = [](R& s, double v) { s.scenario.reference.goal.y = v; }, .key = "y", .alias = "goal_y"},
      {.name = "start_x", .section = S::Start, .unit = "m", .range = limits::kPosition,
       .help = "the start pose's x", .get = [](const R& s) { return s.scenario.start.x; },
       .set = [](R& s, double v) { s.scenario.start.x = v; }, .key = "x", .label = "start x (m)"},
      {.name = "start_y", .section = S::Start, .unit = "m", .range = limits::kPosition,
       .help = "the start pose's y", .get = [](const R& s) { return s.scenario.start.y; },
       .set = [](R& s, double v) { s.scenario.start.y = v; }, .key = "y", .label = "start y (m)"},
      {.name = "start_theta", .section = S::Start, .unit = "rad", .range = limits::kAngle,
       .help = "the start pose's heading", .get = [](const R& s) { return s.scenario.start.theta; },
       .set = [](R& s, double v) { s.scenario.start.theta = v; }, .key = "theta", .label = "start theta (rad)"},
      // The input bounds (21); 0 lies inside each, so that the robot can stop.
      {.name = "v_min", .section = S::Bounds, .unit = "m/s", .range = limits::kVMin,
       .help = "the bound (21) on v, below", .get = [](const R& s) { return s.scenario.bounds.v_min; },
       .set = [](R& s, double v) { s.scenario.bounds.v_min = v; }},
      {.name = "v_max", .section = S::Bounds, .unit = "m/s", .range = limits::kVMax,
       .help = "the bound (21) on v, above", .get = [](const R& s) { return s.scenario.bounds.v_max; },
       .set = [](R& s, double v) { s.scenario.bounds.v_max = v; }},
      {.name = "omega_min", .section = S::Bounds, .unit = "rad/s", .range = limits::kOmegaMin,
       .help = "the bound (21) on omega, below", .get = [](const R& s) { return s.scenario.bounds.omega_min; },
       .set = [](R& s, double v) { s.scenario.bounds.omega_min = v; }},
      {.name = "omega_max", .section = S::Bounds, .unit = "rad/s", .range = limits::kOmegaMax,
       .help = "the bound (21) on omega, above", .get = [](const R& s) { return s.scenario.bounds.omega_max; },
       .set = [](R& s, double v) { s.scenario.bounds.omega_max = v; }},
      {.name = "duration", .section = S::Run, .unit = "s", .range = limits::kDuration,
       .help = "the length of the run", .get = [](const R& s) { return s.scenario.duration; },
       .set = [](R& s, double v) { s.scenario.duration = v; }, .sizesRun = true},
      // When a solve of (7) ends, on either solver (SolverOptions).
      {.name = "tolerance", .section = S::Solver, .range = limits::kTolerance,
       .help = "the convergence tolerance of each solve (Ipopt's tol, and the structured solver's)",
       .get = [](const R& s) { return s.solver.tolerance; }, .set = [](R& s, double v) { s.solver.tolerance = v; },
       .alias = "tol"},
      {.name = "max_iterations", .section = S::Solver, .range = limits::kIterations,
       .help = "the iteration limit of each solve",
       .get = [](const R& s) -> double { return s.solver.maxIterations; },
       .set = [](R& s, double v) { s.solver.maxIterations = int(std::lround(v)); }, .integer = true,
       .alias = "max-iter"},
      {.name = "time_limit", .section = S::Solver, .unit = "s", .range = limits::kTimeLimit,
       .help = "the wall-clock limit of each solve, after which it falls back to the previous plan; 0: none "
               "(a run on a robot or paced keeps 80 % of dt); a limit makes the control depend on the machine",
       .get = [](const R& s) { return s.solver.timeLimit; }, .set = [](R& s, double v) { s.solver.timeLimit = v; },
       .alias = "time-limit"},
      // A study's knobs over the simulator's effects: one number each, where the simulator
      // has a switch and its values.
      {.name = "noise", .section = S::Simulator, .unit = "m, rad", .range = limits::kNoiseSigma,
       .help = "measurement noise: sigma in m on the position and in rad on the heading; 0 is off",
       .get = [](const R& s) { return s.simulator.noise ? s.simulator.noisePosition : 0.0; },
       .set = [](R& s, double v) {
         s.simulator.noise = v > 0.0;
         s.simulator.noisePosition = v;
         s.simulator.noiseHeading = v;
       },
       .label = "noise sigma (m, rad)"},
      {.name = "delay", .section = S::Simulator, .range = kDelayRange,
       .help = "one-step actuation delay: 0 off, 1 on",
       .get = [](const R& s) { return s.simulator.actuationDelay ? 1.0 : 0.0; },
       .set = [](R& s, double v) { s.simulator.actuationDelay = v != 0.0; }, .integer = true,
       .label = "actuation delay (0 off, 1 on)"},
      {.name = "accel", .section = S::Simulator, .unit = "m/s^2", .range = kAccelRange,
       .help = "linear acceleration limit, the angular one scaled with it (0.3 m/s^2 with 100 deg/s^2 is the Pioneer 3-AT)",
       .get = [](const R& s) { return s.simulator.maxLinearAcceleration; },
       .set = [](R& s, double v) {
         s.simulator.accelerationLimits = true;
         s.simulator.maxLinearAcceleration = v;
         s.simulator.maxAngularAcceleration = v * kAngularPerLinear;
       },
       .label = "acceleration limit (m/s^2)"},

  };
  return t;
}

std::deque<Parameter>& table() {
  static std::deque<Parameter> t = builtIn();
  return t;
}

bool equalName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::string_view toString(Section s) {
  switch (s) {
    case Section::Controller: return "controller";
    case Section::Bounds: return "bounds";
    case Section::Start: return "start";
    case Section::Goal: return "reference.goal";
    case Section::Run: return "";
    case Section::Solver: return "solver";
    case Section::Simulator: return "simulator";
  }
  return "";
}

std::string Parameter::path() const {
  const std::string_view section = toString(this->section);
  return section.empty() ? fileKey() : std::string(section) + "." + fileKey();
}

std::string Parameter::axisLabel() const {
  if (!label.empty()) return std::string(label);
  return std::string(name) + (unit.empty() ? "" : " (" + std::string(unit) + ")");
}

double Parameter::value(const RunSettings& s) const {
  if (get) return get(s);
  const auto it = s.scenario.extra.find(name);
  return it == s.scenario.extra.end() ? initial : it->second;
}

std::optional<std::string> Parameter::apply(RunSettings& s, double v) const {
  if (!range.contains(v))
    return std::string(name) + " = " + messageNumber(v) + " is outside " + range.text() +
           (unit.empty() ? "" : " " + std::string(unit));
  if (integer && v != std::round(v)) return std::string(name) + " takes whole numbers, not " + messageNumber(v);
  if (auto why = whyNotFor(s.scenario)) return why;
  const double before = value(s);
  assign(s, v);
  if (sizesRun)
    if (auto e = limits::runSizeError(s.scenario)) {
      assign(s, before);
      return std::string(name) + " = " + messageNumber(v) + ": " + *e;
    }
  return std::nullopt;
}

void Parameter::assign(RunSettings& s, double v) const {
  if (set) set(s, v);
  else s.scenario.extra[std::string(name)] = v;
}

const std::deque<Parameter>& parameters() { return table(); }

const Parameter* findParameter(std::string_view name) {
  for (const Parameter& p : table())
    if (equalName(p.name, name) || (!p.alias.empty() && equalName(p.alias, name))) return &p;
  return nullptr;
}

std::string parameterNames() {
  std::string out;
  for (const Parameter& p : table()) out += (out.empty() ? "" : ", ") + std::string(p.name);
  return out;
}

const Parameter& registerParameter(Parameter p) {
  const bool wellFormed = !p.name.empty() && std::all_of(p.name.begin(), p.name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_';
  });
  if (!wellFormed)
    throw std::invalid_argument("a parameter's name is lower-case letters, digits and _, not \"" +
                                std::string(p.name) + "\"");
  if (findParameter(p.name)) throw std::invalid_argument("a parameter named " + std::string(p.name) + " exists");
  if ((p.get == nullptr) != (p.set == nullptr))
    throw std::invalid_argument(std::string(p.name) + ": give both get and set, or neither");
  if (!p.get && !p.range.contains(p.initial))
    throw std::invalid_argument(std::string(p.name) + ": its initial value " + numberText(p.initial) +
                                " is outside " + p.range.text());
  if (p.section == Section::Goal || p.section == Section::Start)
    throw std::invalid_argument(std::string(p.name) + ": a pose has its three members");
  if (p.section == Section::Solver && !p.get)
    throw std::invalid_argument(std::string(p.name) + ": a solver's setting is a member of its settings, with get and set");
  table().push_back(p);
  return table().back();
}

std::optional<std::string> Parameter::whyNotFor(const Scenario& s) const {
  if (section == Section::Goal && s.reference.kind != ReferenceKind::Parking)
    return std::string(name) + " is a parking goal's, and " + s.name + " tracks a trajectory";
  if (design && s.design != *design)
    return std::string(name) + " is the " + std::string(toString(*design)) + " design's, and the run's design is " +
           std::string(toString(s.design));
  return std::nullopt;
}

const Parameter& parameter(std::string_view name) {
  if (const Parameter* p = findParameter(name)) return *p;
  throw std::invalid_argument("no parameter named " + std::string(name) + " (" + parameterNames() + ")");
}

std::string messageNumber(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string numberText(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace wmr::settings
