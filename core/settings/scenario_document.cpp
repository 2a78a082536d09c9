#include "core/settings/scenario_document.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

#include "core/scenario/catalogue.hpp"
#include "core/settings/json_reader.hpp"
#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "core/settings/scenario_io.hpp"

namespace wmr {

// The controller caps a time limit at kLongestTimeLimit without seeing the limits table, and
// files, the CLI and the app accept up to the table's bound: one number, checked here where
// both are in sight.
static_assert(limits::kTimeLimit.hi == SolverSettings::kLongestTimeLimit,
              "the longest time limit a file may set is the controller's cap");

namespace {

constexpr const char* kSolver = "solver";
constexpr const char* kSimulator = "simulator";

// One of a fixed list of names (kSolverNameList, kLinearSolvers), or an error that lists them.
template <class Names>
std::string oneOf(JsonObjectReader& r, const std::string& key, const std::string& fallback, const Names& names) {
  const std::string v = r.string(key, fallback, false);
  std::string list;
  for (const auto& n : names) {
    if (v == n) return v;
    list += (list.empty() ? "" : ", ") + std::string(n);
  }
  throw ScenarioError(r.field(key), "unknown name \"" + v + "\" (expected " + list + ")");
}

SolverSettings readSolver(const json::Document& v) {
  JsonObjectReader r(v, kSolver);
  SolverSettings o;
  o.solver = *solverKind(oneOf(r, "solver", std::string(toString(o.solver)), kSolverNameList));
  o.riccati.realTimeIteration = r.boolean("rti", o.riccati.realTimeIteration);
  if (o.riccati.realTimeIteration && o.solver != SolverKind::Riccati)
    throw ScenarioError(r.field("rti"), "the real-time iteration needs the solver riccati");
  o.ipopt.linearSolver = oneOf(r, "linear_solver", o.ipopt.linearSolver, kLinearSolvers);
  // The numbers are the table's solver rows (tolerance, max_iterations, time_limit).
  RunSettings rs;
  rs.solver = o;
  for (const settings::Parameter& p : settings::parameters())
    if (p.section == settings::Section::Solver)
      p.assign(rs, r.number(p.fileKey(), p.value(rs), false, p.range, p.integer));
  o = rs.solver;
  o.ipopt.optionsFile = r.string("ipopt_options", o.ipopt.optionsFile, false);
  r.finish();
  return o;
}

json::Ordered writeSolver(const SolverSettings& o) {
  json::Ordered out = {{"solver", std::string(toString(o.solver))},
                       {"rti", o.riccati.realTimeIteration},
                       {"linear_solver", o.ipopt.linearSolver}};
  RunSettings rs;
  rs.solver = o;
  for (const settings::Parameter& p : settings::parameters()) {
    if (p.section != settings::Section::Solver) continue;
    if (p.integer) out[p.fileKey()] = std::llround(p.value(rs));
    else out[p.fileKey()] = p.value(rs);
  }
  out["ipopt_options"] = o.ipopt.optionsFile;
  return out;
}

SimulatorOptions readSimulator(const json::Document& v) {
  JsonObjectReader r(v, kSimulator);
  SimulatorOptions o;
  o.noise = r.boolean("noise", o.noise);
  o.noisePosition = r.number("noise_position", o.noisePosition, false, limits::kNoiseSigma);
  o.noiseHeading = r.number("noise_heading", o.noiseHeading, false, limits::kNoiseSigma);
  o.actuationDelay = r.boolean("actuation_delay", o.actuationDelay);
  o.accelerationLimits = r.boolean("acceleration_limits", o.accelerationLimits);
  o.maxLinearAcceleration = r.number("max_linear_acceleration", o.maxLinearAcceleration, false, limits::kAcceleration);
  o.maxAngularAcceleration = r.number("max_angular_acceleration", o.maxAngularAcceleration, false, limits::kAcceleration);
  o.slip = r.boolean("slip", o.slip);
  o.slipLinear = r.number("slip_linear", o.slipLinear, false, limits::kSlipFactor);
  o.slipAngular = r.number("slip_angular", o.slipAngular, false, limits::kSlipFactor);
  o.slipSpread = r.number("slip_spread", o.slipSpread, false, limits::kSlipSpread);
  o.quantization = r.boolean("quantization", o.quantization);
  o.seed = static_cast<std::uint32_t>(r.number("seed", o.seed, false, limits::kSeed, true));
  o.substeps = static_cast<int>(r.number("substeps", o.substeps, false, limits::kSimulatorSubsteps, true));
  r.finish();
  return o;
}

json::Ordered writeSimulator(const SimulatorOptions& o) {
  return {{"noise", o.noise},
          {"noise_position", o.noisePosition},
          {"noise_heading", o.noiseHeading},
          {"actuation_delay", o.actuationDelay},
          {"acceleration_limits", o.accelerationLimits},
          {"max_linear_acceleration", o.maxLinearAcceleration},
          {"max_angular_acceleration", o.maxAngularAcceleration},
          {"slip", o.slip},
          {"slip_linear", o.slipLinear},
          {"slip_angular", o.slipAngular},
          {"slip_spread", o.slipSpread},
          {"quantization", o.quantization},
          {"seed", o.seed},
          {"substeps", o.substeps}};
}

}  // namespace

ScenarioDocument scenarioDocumentFromJson(const std::string& text) {
  const json::Document doc = parseScenarioText(text);
  ScenarioDocument d;
  d.scenario = scenarioFromDocument(doc, {kSolver, kSimulator});
  if (const auto it = doc.find(kSolver); it != doc.end()) d.solver = readSolver(*it);
  if (const auto it = doc.find(kSimulator); it != doc.end()) d.simulator = readSimulator(*it);
  return d;
}

std::string scenarioDocumentToJson(const ScenarioDocument& d) {
  json::Ordered doc = scenarioToDocument(d.scenario);
  if (d.solver) doc[kSolver] = writeSolver(*d.solver);
  if (d.simulator) doc[kSimulator] = writeSimulator(*d.simulator);
  return json::write(doc) + "\n";
}

ScenarioDocument loadScenarioDocument(const std::string& path) {
  const std::string text = readScenarioText(path);
  try {
    return scenarioDocumentFromJson(text);
  } catch (const ScenarioError& e) {
    throw ScenarioError(e.field, e.reason, path);
  }
}

void saveScenarioDocument(const ScenarioDocument& d, const std::string& path) {
  writeScenarioText(scenarioDocumentToJson(d), path);
}

ScenarioDocument resolveScenarioDocument(const std::string& nameOrPath) {
  if (isCatalogueName(nameOrPath)) return {*findScenario(nameOrPath), std::nullopt, std::nullopt};
  return loadScenarioDocument(nameOrPath);
}

}  // namespace wmr
