#include "core/experiment/study/study_param.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/scenario/limits.hpp"

namespace wmr::study {

namespace {

// The Pioneer's default ratio of angular to linear acceleration limit (SimulatorOptions):
// sweeping "the acceleration limit" scales both, so the robot stays the same robot.
constexpr double kAngularPerLinear = 1.74533 / 0.3;

// The delay is an effect on or off. Noise sweeps the simulator's own limit (its panel's and a
// file's); the linear acceleration stops at 10 m/s^2, so that the angular one it scales stays
// inside limits::kAcceleration too.
const limits::Range kDelayRange{0.0, 1.0};
const limits::Range kAccelRange{0.0, 10.0, true};

bool equalName(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

const limits::Range& rangeOf(Param p) {
  switch (p) {
    case Param::Q11: case Param::Q22: case Param::Q33: case Param::R11: case Param::R22:
      return limits::kWeight;
    case Param::Alpha: case Param::Beta: return limits::kGain;
    case Param::N: return limits::kN;
    case Param::Dt: return limits::kDt;
    case Param::ThetaR: case Param::StartTheta: return limits::kAngle;
    case Param::GoalX: case Param::GoalY: case Param::StartX: case Param::StartY:
      return limits::kPosition;
    case Param::VMin: return limits::kVMin;
    case Param::VMax: return limits::kVMax;
    case Param::OmegaMin: return limits::kOmegaMin;
    case Param::OmegaMax: return limits::kOmegaMax;
    case Param::Noise: return limits::kNoiseSigma;
    case Param::Delay: return kDelayRange;
    case Param::Accel: return kAccelRange;
  }
  return limits::kGain;
}

}  // namespace

std::string number(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

const std::vector<ParamInfo>& params() {
  static const std::vector<ParamInfo> list = {
      {Param::Q11, "q11", "q11", "", false, true, "Q's weight on x_e (13)"},
      {Param::Q22, "q22", "q22", "", false, true, "Q's weight on y_e (13)"},
      {Param::Q33, "q33", "q33", "", false, true, "Q's weight on theta_e (13)"},
      {Param::R11, "r11", "r11", "", false, true, "R's weight on v (13)"},
      {Param::R22, "r22", "r22", "", false, true, "R's weight on omega (13)"},
      {Param::Alpha, "alpha", "alpha", "", false, true, "the terminal controller's gain (15)"},
      {Param::Beta, "beta", "beta", "", false, true, "the terminal controller's gain (15)"},
      {Param::N, "N", "N (steps)", "steps", true, false, "prediction steps, T = N dt"},
      {Param::Dt, "dt", "dt (s)", "s", false, false, "the controller's step"},
      {Param::ThetaR, "theta_r", "theta_r (rad)", "rad", false, false, "the goal's heading (parking)"},
      {Param::GoalX, "x_r", "x_r (m)", "m", false, false, "the goal's x (parking)"},
      {Param::GoalY, "y_r", "y_r (m)", "m", false, false, "the goal's y (parking)"},
      {Param::StartX, "start_x", "start x (m)", "m", false, false, "the start pose's x"},
      {Param::StartY, "start_y", "start y (m)", "m", false, false, "the start pose's y"},
      {Param::StartTheta, "start_theta", "start theta (rad)", "rad", false, false,
       "the start pose's heading"},
      {Param::VMin, "v_min", "v_min (m/s)", "m/s", false, false, "the bound (21) on v, below"},
      {Param::VMax, "v_max", "v_max (m/s)", "m/s", false, false, "the bound (21) on v, above"},
      {Param::OmegaMin, "omega_min", "omega_min (rad/s)", "rad/s", false, false,
       "the bound (21) on omega, below"},
      {Param::OmegaMax, "omega_max", "omega_max (rad/s)", "rad/s", false, false,
       "the bound (21) on omega, above"},
      {Param::Noise, "noise", "noise sigma (m, rad)", "m, rad", false, false,
       "measurement noise: sigma in m on the position and in rad on the heading; 0 is off"},
      {Param::Delay, "delay", "actuation delay (0 off, 1 on)", "", true, false,
       "one-step actuation delay: 0 off, 1 on"},
      {Param::Accel, "accel", "acceleration limit (m/s^2)", "m/s^2", false, false,
       "linear acceleration limit, the angular one scaled with it (0.3 m/s^2 with 100 deg/s^2 "
       "is the Pioneer 3-AT)"},
  };
  return list;
}

const ParamInfo& info(Param p) {
  for (const ParamInfo& i : params())
    if (i.param == p) return i;
  return params().front();
}

std::optional<Param> findParam(std::string_view name) {
  for (const ParamInfo& i : params())
    if (equalName(i.name, name)) return i.param;
  // The goal's coordinates by the names a reader of the paper may try first.
  if (equalName(name, "goal_x")) return Param::GoalX;
  if (equalName(name, "goal_y")) return Param::GoalY;
  if (equalName(name, "goal_theta")) return Param::ThetaR;
  return std::nullopt;
}

std::string paramNames() {
  std::string out;
  for (const ParamInfo& i : params()) {
    if (!out.empty()) out += ", ";
    out += i.name;
  }
  return out;
}

double valueOf(const CellSettings& c, Param p) {
  const Scenario& s = c.scenario;
  const SimulatorOptions& o = c.simulator;
  switch (p) {
    case Param::Q11: return s.weights.q11;
    case Param::Q22: return s.weights.q22;
    case Param::Q33: return s.weights.q33;
    case Param::R11: return s.weights.r11;
    case Param::R22: return s.weights.r22;
    case Param::Alpha: return s.gains.alpha;
    case Param::Beta: return s.gains.beta;
    case Param::N: return s.N;
    case Param::Dt: return s.dt;
    case Param::ThetaR: return s.reference.goal.theta;
    case Param::GoalX: return s.reference.goal.x;
    case Param::GoalY: return s.reference.goal.y;
    case Param::StartX: return s.start.x;
    case Param::StartY: return s.start.y;
    case Param::StartTheta: return s.start.theta;
    case Param::VMin: return s.bounds.vMin;
    case Param::VMax: return s.bounds.vMax;
    case Param::OmegaMin: return s.bounds.omegaMin;
    case Param::OmegaMax: return s.bounds.omegaMax;
    case Param::Noise: return o.noise ? o.noisePosition : 0.0;
    case Param::Delay: return o.actuationDelay ? 1.0 : 0.0;
    case Param::Accel: return o.maxLinearAcceleration;
  }
  return 0.0;
}

std::optional<std::string> apply(CellSettings& c, Param p, double v) {
  const ParamInfo& pi = info(p);
  const limits::Range& range = rangeOf(p);
  if (!range.contains(v))
    return std::string(pi.name) + " = " + number(v) + " is outside " + range.text() +
           (pi.unit.empty() ? "" : " " + std::string(pi.unit));
  if (pi.integer && v != std::round(v))
    return std::string(pi.name) + " takes whole numbers, not " + number(v);
  Scenario& s = c.scenario;
  SimulatorOptions& o = c.simulator;
  const bool goal = p == Param::ThetaR || p == Param::GoalX || p == Param::GoalY;
  if (goal && s.reference.kind != ReferenceKind::Parking)
    return std::string(pi.name) + " is a parking goal's, and " + s.name + " tracks a trajectory";
  switch (p) {
    case Param::Q11: s.weights.q11 = v; break;
    case Param::Q22: s.weights.q22 = v; break;
    case Param::Q33: s.weights.q33 = v; break;
    case Param::R11: s.weights.r11 = v; break;
    case Param::R22: s.weights.r22 = v; break;
    case Param::Alpha: s.gains.alpha = v; break;
    case Param::Beta: s.gains.beta = v; break;
    case Param::N: s.N = int(std::lround(v)); break;
    case Param::Dt: s.dt = v; break;
    case Param::ThetaR: s.reference.goal.theta = v; break;
    case Param::GoalX: s.reference.goal.x = v; break;
    case Param::GoalY: s.reference.goal.y = v; break;
    case Param::StartX: s.start.x = v; break;
    case Param::StartY: s.start.y = v; break;
    case Param::StartTheta: s.start.theta = v; break;
    case Param::VMin: s.bounds.vMin = v; break;
    case Param::VMax: s.bounds.vMax = v; break;
    case Param::OmegaMin: s.bounds.omegaMin = v; break;
    case Param::OmegaMax: s.bounds.omegaMax = v; break;
    case Param::Noise:
      o.noise = v > 0.0;
      o.noisePosition = v;
      o.noiseHeading = v;
      break;
    case Param::Delay: o.actuationDelay = v != 0.0; break;
    case Param::Accel:
      o.accelerationLimits = true;
      o.maxLinearAcceleration = v;
      o.maxAngularAcceleration = v * kAngularPerLinear;
      break;
  }
  if (p == Param::N || p == Param::Dt)
    if (auto e = limits::runSizeError(s)) return std::string(pi.name) + " = " + number(v) + ": " + *e;
  return std::nullopt;
}

}  // namespace wmr::study
