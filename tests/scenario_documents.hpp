#pragma once
// Scenario files with their solver and simulator sections, generated over the catalogue and
// over the ends of every range of limits.hpp: what the round-trip tests of the file format
// (test_scenario_document) and of the app's Save and Open (test_gui_files) go through.
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "core/settings/scenario_document.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"

namespace wmr::testing {

struct DocumentCase {
  std::string label;
  ScenarioDocument document;
};

// A limited setting of a file's sections: its JSON path, its range and where it lives.
struct SettingEdge {
  const char* field;
  const limits::Range* range;
  std::function<void(ScenarioDocument&, double)> set;
};

inline std::vector<SettingEdge> settingEdges() {
  using D = ScenarioDocument;
  return {
      {"solver.tolerance", &limits::kTolerance, [](D& d, double v) { d.solver->tolerance = v; }},
      {"solver.max_iterations", &limits::kIterations, [](D& d, double v) { d.solver->maxIterations = int(v); }},
      {"solver.time_limit", &limits::kTimeLimit, [](D& d, double v) { d.solver->timeLimit = v; }},
      {"simulator.noise_position", &limits::kNoiseSigma, [](D& d, double v) { d.simulator->noisePosition = v; }},
      {"simulator.noise_heading", &limits::kNoiseSigma, [](D& d, double v) { d.simulator->noiseHeading = v; }},
      {"simulator.max_linear_acceleration", &limits::kAcceleration,
       [](D& d, double v) { d.simulator->maxLinearAcceleration = v; }},
      {"simulator.max_angular_acceleration", &limits::kAcceleration,
       [](D& d, double v) { d.simulator->maxAngularAcceleration = v; }},
      {"simulator.slip_linear", &limits::kSlipFactor, [](D& d, double v) { d.simulator->slipLinear = v; }},
      {"simulator.slip_angular", &limits::kSlipFactor, [](D& d, double v) { d.simulator->slipAngular = v; }},
      {"simulator.slip_spread", &limits::kSlipSpread, [](D& d, double v) { d.simulator->slipSpread = v; }},
      {"simulator.seed", &limits::kSeed, [](D& d, double v) { d.simulator->seed = std::uint32_t(v); }},
      {"simulator.substeps", &limits::kSimulatorSubsteps, [](D& d, double v) { d.simulator->substeps = int(v); }},
  };
}

// The smallest value inside a range (a shade above an open end) and the largest.
inline std::vector<double> endsOf(const limits::Range& r) {
  return {r.loOpen ? r.lo + 1e-9 * std::max(1.0, std::abs(r.lo)) : r.lo, r.hi};
}

// Per catalogue scenario: no sections; the defaults; every effect on with the other names;
// and each limited setting at both ends of its range.
inline std::vector<DocumentCase> documentCases() {
  std::vector<DocumentCase> out;
  for (const Scenario& s : paperScenarios()) {
    out.push_back({s.name + " without settings", {s, std::nullopt, std::nullopt}});
    out.push_back({s.name + " defaults", {s, SolverSettings{}, SimulatorOptions{}}});
    ScenarioDocument on{s, SolverSettings{}, SimulatorOptions{}};
    on.solver->solver = SolverKind::Riccati;
    on.solver->riccati.realTimeIteration = true;
    on.solver->ipopt.linearSolver = "mumps";
    on.solver->ipopt.optionsFile = "/tmp/wmr-nmpc-test/ipopt options.opt";
    SimulatorOptions& so = *on.simulator;
    so.noise = so.actuationDelay = so.accelerationLimits = so.slip = so.quantization = true;
    out.push_back({s.name + " every effect", on});
    for (const SettingEdge& e : settingEdges()) {
      for (const double v : endsOf(*e.range)) {
        ScenarioDocument d{s, SolverSettings{}, SimulatorOptions{}};
        e.set(d, v);
        out.push_back({s.name + " " + e.field + " = " + std::to_string(v), d});
      }
    }
  }
  return out;
}

}  // namespace wmr::testing
