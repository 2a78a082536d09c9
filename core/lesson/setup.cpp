#include "core/lesson/evaluate.hpp"

#include "core/settings/scenario_document.hpp"
#include "core/experiment/study/study.hpp"
#include "core/lesson/lane.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"

namespace wmr::lesson {

bool sameSettings(const study::CellSettings& a, const study::CellSettings& b) {
  // The document's text is every field a run depends on, written exactly.
  return scenarioDocumentToJson({a.scenario, std::nullopt, a.simulator}) ==
         scenarioDocumentToJson({b.scenario, std::nullopt, b.simulator});
}

bool ranCurrent(const LessonState& s) {
  return !s.lastRun.empty() && s.lastRunSettings && sameSettings(*s.lastRunSettings, s.current) &&
         s.lastRunCompare == s.compare && s.lastRunSettings->solver.solver == s.current.solver.solver &&
         s.lastRunSettings->solver.riccati.realTimeIteration == s.current.solver.riccati.realTimeIteration;
}

void recordRun(LessonState& s, std::vector<LaneResult> lanes) {
  s.lastRun = std::move(lanes);
  s.lastRunSettings = s.current;
  s.lastRunCompare = s.compare;
}

const LaneResult* laneFor(const LessonState& s, std::optional<TerminalDesign> design, std::string& why) {
  if (!design) {
    if (s.lastRun.size() > 1)
      throw LessonError("", "design", "the run has " + std::to_string(s.lastRun.size()) +
                                          " lanes (a compare step): name the design whose metric is meant");
    return &s.lastRun.front();
  }
  for (const LaneResult& l : s.lastRun)
    if (l.design == *design) return &l;
  why = "the last run has no " + std::string(toString(*design)) + " design";
  return nullptr;
}

std::string sentenceName(const study::MetricInfo& m) {
  std::string label(m.label);
  const std::string unit = " (" + std::string(m.unit) + ")";
  if (!m.unit.empty() && label.size() > unit.size() && label.ends_with(unit)) label.resize(label.size() - unit.size());
  // A definition after the name ("final |e| = |(x_e, y_e)|") would read as a second "=".
  if (const std::size_t def = label.find(" = "); def != std::string::npos) label.resize(def);
  return label;
}

study::CellSettings applySetup(const Setup& setup, study::CellSettings settings) {
  if (setup.scenario) {
    const auto s = findScenario(*setup.scenario);
    if (!s) throw LessonError("", "setup.scenario", "no catalogue scenario '" + *setup.scenario + "'");
    // A step that names a scenario starts it afresh: the catalogue's values on a simulator
    // without effects.
    settings.scenario = *s;
    settings.simulator = SimulatorOptions{};
  }
  if (setup.design) settings.scenario.design = *setup.design;
  if (setup.compare) settings.scenario.design = TerminalDesign::Equality;  // the first lane's
  if (setup.duration) {
    Scenario& sc = settings.scenario;
    sc.duration = *setup.duration;
    if (sc.duration < sc.dt) throw LessonError("", "setup.duration", "shorter than one step dt = " + study::number(sc.dt) + " s");
    if (const auto e = limits::runSizeError(sc)) throw LessonError("", "setup.duration", *e);
  }
  for (const auto& [p, v] : setup.params)
    if (const auto refused = study::apply(settings, p, v))
      throw LessonError("", "setup.params." + std::string(study::info(p).name), *refused);
  return settings;
}

void applySetup(const Setup& setup, LessonState& s) {
  s.current = applySetup(setup, s.current);
  s.compare = setup.compare;
  SolverSettings& solver = s.current.solver;
  if (setup.solver) {
    solver.solver = *setup.solver;
    if (*setup.solver != SolverKind::Riccati) solver.riccati.realTimeIteration = false;
  }
  if (setup.realTimeIteration) solver.riccati.realTimeIteration = *setup.realTimeIteration;
  s.atStepStart = s.current;
}

std::vector<LaneResult> runSettings(const study::CellSettings& settings, bool compare) {
  study::StudyConfig config;
  config.base = settings;
  config.compare = compare;
  // One cell: a list axis holding the settings' own N.
  study::StudyAxis axis;
  axis.param = study::param("N");
  axis.values = {double(settings.scenario.N)};
  config.axes = {axis};
  // No wall clock: the iteration limit alone ends a solve, so the run is the same on every machine.
  config.base.solver.realTime = false;
  config.base.solver.timeLimit = 0.0;
  try {
    study::validate(config);
  } catch (const study::StudyError& e) {
    throw LessonError("", "", std::string("the settings cannot run: ") + e.what());
  }
  const study::Study one(config, 1);
  const study::CellResult r = one.runCell(0, std::stop_token{});
  if (!r.error.empty()) throw LessonError("", "", "the run could not start: " + r.error);
  std::vector<LaneResult> out;
  for (const study::CellMetrics& m : r.lanes) out.push_back({m.design, m});
  return out;
}

void runCurrent(LessonState& s) { recordRun(s, runSettings(s.current, s.compare)); }

}  // namespace wmr::lesson
