#include "core/scenario/catalogue.hpp"

#include <numbers>

namespace wmr {

Scenario paperParking(bool forward, int thetaDegrees) {
  Scenario s;
  s.name = std::string(forward ? "forward-" : "parallel-") + std::to_string(thetaDegrees);
  const double theta = thetaDegrees * std::numbers::pi / 180.0;
  s.reference.kind = ReferenceKind::Parking;
  // Forward parking to (2, 2, theta_r), parallel parking to (0, 2, theta_r) (section IV).
  s.reference.goal = Pose{forward ? 2.0 : 0.0, 2.0, theta};
  s.description = std::string(forward ? "Forward" : "Parallel") + " parking to (" +
                  (forward ? "2" : "0") + " m, 2 m, " + std::to_string(thetaDegrees) +
                  " deg), paper Table I";
  s.start = Pose{0.0, 0.0, 0.0};
  s.duration = 30.0;
  s.dt = 0.3;
  s.N = 30;
  s.weights = Weights{1.0, 1.0, 0.2, 0.125, 0.8};
  s.gains = TerminalGains{4.0, 1.0};
  s.bounds = InputBounds{};
  return s;
}

Scenario paperTracking(ReferenceKind kind) {
  Scenario s;
  const bool circle = kind == ReferenceKind::Circle;
  s.name = circle ? "circle" : "eight";
  s.description = circle ? "Tracking of the circle (19), paper Figs. 4-5"
                         : "Tracking of the figure eight (20), paper Figs. 4-5";
  s.reference.kind = circle ? ReferenceKind::Circle : ReferenceKind::Eight;
  s.reference.sinusoid = circle ? SinusoidParams::circle19() : SinusoidParams::eight20();
  s.start = Pose{0.0, 0.0, 0.0};
  s.duration = circle ? 25.0 : 45.0;
  s.dt = 0.2;
  s.N = 30;
  s.weights = Weights{0.5, 0.5, 0.01, 0.25, 0.125};
  s.gains = TerminalGains{2.0, 8.0};
  s.bounds = InputBounds{};
  return s;
}

const std::vector<Scenario>& paperScenarios() {
  static const std::vector<Scenario> all = [] {
    std::vector<Scenario> v;
    for (const bool forward : {true, false})
      for (const int deg : {0, 90, 180, 270}) v.push_back(paperParking(forward, deg));
    v.push_back(paperTracking(ReferenceKind::Circle));
    v.push_back(paperTracking(ReferenceKind::Eight));
    return v;
  }();
  return all;
}

std::optional<Scenario> findScenario(const std::string& name) {
  for (const auto& s : paperScenarios())
    if (s.name == name) return s;
  return std::nullopt;
}

}  // namespace wmr
