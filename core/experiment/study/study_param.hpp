#pragma once
// The settings a parameter study can sweep: a scenario's controller (Q, R of (13), alpha,
// beta of (15), N, dt), its goal and start, the bounds (21) and the simulator's effects.
// One table names them, gives their units and ranges, and sets a value into a scenario, so
// that the CLI, the app and the tests sweep the same things.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scenario/scenario.hpp"
#include "core/simulation/simulator_options.hpp"

namespace wmr::study {

enum class Param {
  Q11, Q22, Q33, R11, R22,  // (13)
  Alpha, Beta,              // (15)
  N, Dt,
  ThetaR, GoalX, GoalY,     // the parking goal x_r
  StartX, StartY, StartTheta,
  VMin, VMax, OmegaMin, OmegaMax,  // (21)
  Noise,   // measurement noise sigma: m on the position, rad on the heading; 0 is off
  Delay,   // one-step actuation delay: 0 off, 1 on
  Accel,   // linear acceleration limit, m/s^2 (the angular one scaled with it)
};

struct ParamInfo {
  Param param;
  std::string_view name;   // as --param spells it
  std::string_view label;  // as an axis shows it, with its unit: "q22", "theta_r (rad)"
  std::string_view unit;   // "" for a pure number
  bool integer = false;    // whole values only (N, Delay)
  bool conditions = false; // enters (17a)/(17b)
  std::string_view help;
};

const std::vector<ParamInfo>& params();
const ParamInfo& info(Param p);
// A value as the study's messages print it: six significant digits.
std::string number(double v);
// The parameter of that name (case does not matter), or nothing.
std::optional<Param> findParam(std::string_view name);
// "q11, q22, ...": every name, for messages and help.
std::string paramNames();

// What one grid point runs: a scenario and the simulator it runs on.
struct CellSettings {
  Scenario scenario;
  SimulatorOptions simulator;
};

// The value of p in these settings (what the base study has before a sweep).
double valueOf(const CellSettings& c, Param p);
// Sets p to v. Returns what is wrong with v for p (outside the limits table, a goal heading
// for a tracking scenario, bounds that no longer contain zero ...), nothing when v was set.
std::optional<std::string> apply(CellSettings& c, Param p, double v);

}  // namespace wmr::study
