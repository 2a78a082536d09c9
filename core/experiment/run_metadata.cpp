#include "core/experiment/run_metadata.hpp"

#include <charconv>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/experiment/run_verdict.hpp"
#include "core/settings/parameter.hpp"
#include "core/settings/run_settings.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_label.hpp"

namespace wmr {

namespace {

std::string num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}
std::string flag(bool b) { return b ? "on" : "off"; }

std::string nowUtc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

std::string describeChange(const ControllerChange& c) {
  RunSettings settings;
  settings.scenario = c.scenario;
  std::string out = "k=" + std::to_string(c.k) + "; t=" + timeText(c.t) +
                    "; design=" + std::string(toString(c.scenario.design));
  // The controller's parameters but dt, which waits for the next run (controller_panel.hpp).
  for (const settings::Parameter& p : settings::parameters())
    if (p.section == settings::Section::Controller && p.name != "dt")
      out += "; " + std::string(p.name) + "=" + num(p.value(settings));
  const SolverSettings& o = c.solver;
  return out + "; solver=" + std::string(toString(o.solver)) + "; rti=" + flag(o.riccati.realTimeIteration) +
         "; tolerance=" + num(o.tolerance) + "; max_iterations=" + std::to_string(o.maxIterations) +
         "; linear_solver=" + o.ipopt.linearSolver;
}

CsvMetadata runMetadata(const RunDescription& d, const std::string& date) {
  // The name and description that the scenario's content calls for, whoever ran it.
  const Scenario s = labelledByContent(d.settings.scenario);
  CsvMetadata m;
  m.set("format", kLogFormat);
  m.set("app", d.app);
  m.set("version", d.version);
  m.set("date", date.empty() ? nowUtc() : date);
  m.set("scenario", s.name);
  m.set("description", s.description);
  m.set("design", std::string(toString(s.design)));
  m.set("plant", d.plant);
  if (!d.link.empty()) m.set("link", d.link);
  // The outcome in the words of every output; the program reads the fields after it.
  const RunOutcome& oc = d.outcome;
  m.set("outcome", describeOutcome(oc));
  m.set("outcome.end", toString(oc.end));
  m.set("outcome.message", oc.message);
  m.set("outcome.failed_solves", std::to_string(oc.failedSolves));
  m.set("outcome.real_time_plant", flag(oc.realTimePlant));
  // The measurement after the last step, which the final error of Table I is taken from.
  m.set("outcome.steps", std::to_string(oc.steps));
  m.set("outcome.final_time", num(oc.finalTime));
  m.set("outcome.final_state", num(oc.finalState(0)) + " " + num(oc.finalState(1)) + " " + num(oc.finalState(2)));
  m.set("outcome.final_velocity", num(oc.finalVelocity(0)) + " " + num(oc.finalVelocity(1)));
  m.set("outcome.last_command", num(oc.lastCommand(0)) + " " + num(oc.lastCommand(1)));
  // For the reader of the file; the program reads them from scenario.json.
  // Every parameter of the table at its path ("controller.q11", "bounds.v_min", "start.x"),
  // registered ones too, a parking goal's only for parking; for the reader of the file, the
  // program reads them from scenario.json.
  using settings::Section;
  for (const settings::Parameter& p : settings::parameters())
    if (p.inFile() && p.section != Section::Solver && p.appliesTo(s))
      m.set(p.path(), num(p.value(d.settings)));
  m.set("controller.substeps", std::to_string(d.settings.substeps));
  const SolverSettings& o = d.settings.solver;
  m.set("solver.solver", std::string(toString(o.solver)));
  m.set("solver.rti", flag(o.riccati.realTimeIteration));
  for (const settings::Parameter& p : settings::parameters())  // tolerance, max_iterations, time_limit
    if (p.section == Section::Solver) m.set(p.path(), num(p.value(d.settings)));
  m.set("solver.real_time", flag(o.realTime));
  // Said in words, for whoever cites the log: whether the clock could have cut a solve short.
  m.set("solver.deterministic",
        o.dependsOnMachine() ? "no: a wall-clock limit of " + num(o.wallClockLimit(s.dt)) +
                                   " s per solve, so the control depends on the machine's speed and load"
                             : "yes: no wall-clock limit, the iteration limit ends a solve");
  m.set("solver.warm_start", flag(o.warmStart));
  m.set("solver.linear_solver", o.ipopt.linearSolver);
  m.set("solver.ipopt_options", o.ipopt.optionsFile);
  // What the file said, read again now: a path alone says nothing once the file changes.
  if (!o.ipopt.optionsFile.empty())
    m.set("solver.ipopt_options_content", nmpc::ipoptOptionsContent(o.ipopt.optionsFile));
  if (d.simulated) {
    const SimulatorOptions& so = d.settings.simulator;
    m.set("simulator.noise", flag(so.noise));
    m.set("simulator.noise_position", num(so.noisePosition));
    m.set("simulator.noise_heading", num(so.noiseHeading));
    m.set("simulator.actuation_delay", flag(so.actuationDelay));
    m.set("simulator.acceleration_limits", flag(so.accelerationLimits));
    m.set("simulator.max_linear_acceleration", num(so.maxLinearAcceleration));
    m.set("simulator.max_angular_acceleration", num(so.maxAngularAcceleration));
    m.set("simulator.slip", flag(so.slip));
    m.set("simulator.slip_linear", num(so.slipLinear));
    m.set("simulator.slip_angular", num(so.slipAngular));
    m.set("simulator.slip_spread", num(so.slipSpread));
    m.set("simulator.quantization", flag(so.quantization));
    m.set("simulator.seed", std::to_string(so.seed));
    m.set("simulator.substeps", std::to_string(so.substeps));
  }
  for (std::size_t i = 0; i < d.changes.size(); ++i)
    m.set("controller.change." + std::to_string(i + 1), describeChange(d.changes[i]));
  // The scenario file's text on one line, its members in their order.
  m.set("scenario.json", nlohmann::ordered_json::parse(scenarioToJson(s)).dump());
  return m;
}

namespace {

struct Reader {
  const CsvMetadata& m;
  const std::string& file;

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw CsvLogError(file, 0, "metadata " + key + ": " + why);
  }
  void number(const std::string& key, double& out) const {
    const std::string* v = m.find(key);
    if (!v) return;
    double x = 0.0;
    const auto r = std::from_chars(v->data(), v->data() + v->size(), x);
    if (v->empty() || r.ec != std::errc() || r.ptr != v->data() + v->size() || !std::isfinite(x))
      fail(key, "\"" + *v + "\" is not a finite number");
    out = x;
  }
  template <class Int>
  void integer(const std::string& key, Int& out) const {
    double x = double(out);
    number(key, x);
    if (x != std::floor(x) || x < double(std::numeric_limits<Int>::min()) ||
        x > double(std::numeric_limits<Int>::max()))
      fail(key, "\"" + *m.find(key) + "\" is not a whole number in range");
    out = Int(x);
  }
  // n numbers separated by spaces.
  bool numbers(const std::string& key, double* out, int n) const {
    const std::string* v = m.find(key);
    if (!v) return false;
    std::size_t at = 0;
    for (int i = 0; i < n; ++i) {
      while (at < v->size() && (*v)[at] == ' ') ++at;
      const auto r = std::from_chars(v->data() + at, v->data() + v->size(), out[i]);
      if (r.ec != std::errc() || !std::isfinite(out[i]))
        fail(key, "\"" + *v + "\" is not " + std::to_string(n) + " finite numbers");
      at = std::size_t(r.ptr - v->data());
    }
    if (v->find_first_not_of(' ', at) != std::string::npos)
      fail(key, "\"" + *v + "\" is not " + std::to_string(n) + " finite numbers");
    return true;
  }
  void onOff(const std::string& key, bool& out) const {
    const std::string* v = m.find(key);
    if (!v) return;
    if (*v != "on" && *v != "off") fail(key, "\"" + *v + "\" is neither on nor off");
    out = *v == "on";
  }
  void text(const std::string& key, std::string& out) const {
    if (const std::string* v = m.find(key)) out = *v;
  }
};

}  // namespace

namespace {

// A log without metadata: the default scenario of its design, dt and the length from its
// times, named after its file.
Scenario withoutMetadata(const CsvLog& log, const std::string& file, TerminalDesign design) {
  Scenario s = *findScenario("forward-90");
  const std::string stem = std::filesystem::path(file).stem().string();
  s.name = stem.empty() ? "run log" : stem;
  s.description = "a run log without metadata";
  s.design = design;
  const auto& rec = log.records;
  if (rec.size() > 1 && limits::kDt.contains(rec[1].t - rec[0].t)) s.dt = rec[1].t - rec[0].t;
  if (!rec.empty() && std::isfinite(rec.back().t)) s.duration = std::max(s.dt, rec.back().t + s.dt);
  return s;
}

}  // namespace

LoggedRun describeLog(const CsvLog& log, const std::string& file) {
  const CsvMetadata& m = log.metadata;
  const Reader r{m, file};
  LoggedRun out;
  RunDescription& d = out.description;
  RunSettings& settings = d.settings;
  d.simulated = false;  // a log says so in its simulator section
  if (const std::string* f = m.find("format"); f && f->rfind("wmr-nmpc-log ", 0) == 0 && *f != kLogFormat)
    r.fail("format", "\"" + *f + "\" is newer than this program reads (" + kLogFormat + ")");
  r.text("app", d.app);
  r.text("version", d.version);
  r.text("date", out.date);
  r.text("plant", d.plant);
  r.text("link", d.link);
  std::optional<TerminalDesign> design;
  if (const std::string* name = m.find("design")) {
    design = parseTerminalDesign(*name);
    if (!design) r.fail("design", "\"" + *name + "\" is not a design of this build (" + terminalDesignNames() + ")");
  }
  if (const std::string* j = m.find("scenario.json")) {
    try {
      // A log written before names followed content may call a changed scenario "forward-90".
      settings.scenario = labelledByContent(scenarioFromJson(*j));
      out.hasScenario = true;
    } catch (const ScenarioError& e) {
      r.fail("scenario.json", e.what());
    } catch (const std::exception& e) {
      r.fail("scenario.json", e.what());
    }
    if (design) settings.scenario.design = *design;
  } else {
    settings.scenario = withoutMetadata(log, file, design.value_or(TerminalDesign::Equality));
  }
  r.integer("controller.substeps", settings.substeps);
  SolverSettings& o = settings.solver;
  std::string solver(toString(o.solver));
  r.text("solver.solver", solver);
  if (const auto kind = solverKind(solver)) o.solver = *kind;
  else r.fail("solver.solver", "\"" + solver + "\" is not ipopt or riccati");
  r.onOff("solver.rti", o.riccati.realTimeIteration);
  {
    RunSettings rs;
    rs.solver = o;
    for (const settings::Parameter& p : settings::parameters()) {
      if (p.section != settings::Section::Solver) continue;
      double v = p.value(rs);
      r.number(p.path(), v);
      if (const auto refused = p.apply(rs, v)) r.fail(p.path(), *refused);  // its range, whole or not
    }
    o = rs.solver;
  }
  if (m.find("solver.real_time")) r.onOff("solver.real_time", o.realTime);
  r.onOff("solver.warm_start", o.warmStart);
  r.text("solver.linear_solver", o.ipopt.linearSolver);
  if (!isLinearSolver(o.ipopt.linearSolver)) r.fail("solver.linear_solver", "\"" + o.ipopt.linearSolver + "\" is not ldl or mumps");
  // Named, never applied: a log that is opened must not choose the options of the next run.
  r.text("solver.ipopt_options", out.ipoptOptionsFile);
  r.text("solver.ipopt_options_content", out.ipoptOptionsContent);
  if (m.find("simulator.noise")) {
    SimulatorOptions so;
    r.onOff("simulator.noise", so.noise);
    r.number("simulator.noise_position", so.noisePosition);
    r.number("simulator.noise_heading", so.noiseHeading);
    r.onOff("simulator.actuation_delay", so.actuationDelay);
    r.onOff("simulator.acceleration_limits", so.accelerationLimits);
    r.number("simulator.max_linear_acceleration", so.maxLinearAcceleration);
    r.number("simulator.max_angular_acceleration", so.maxAngularAcceleration);
    r.onOff("simulator.slip", so.slip);
    r.number("simulator.slip_linear", so.slipLinear);
    r.number("simulator.slip_angular", so.slipAngular);
    r.number("simulator.slip_spread", so.slipSpread);
    r.onOff("simulator.quantization", so.quantization);
    r.integer("simulator.seed", so.seed);
    r.integer("simulator.substeps", so.substeps);
    settings.simulator = so;
    d.simulated = true;
  }
  // Where a paused run's edits took effect; the rest of each value is for the reader.
  for (int i = 1;; ++i) {
    const std::string key = "controller.change." + std::to_string(i);
    const std::string* v = m.find(key);
    if (!v) break;
    int k = -1;
    const char* end = v->data() + v->size();
    const bool prefixed = v->rfind("k=", 0) == 0;
    const auto parsed = std::from_chars(v->data() + (prefixed ? 2 : 0), end, k);
    if (!prefixed || parsed.ec != std::errc() || k < 0 || (parsed.ptr != end && *parsed.ptr != ';'))
      r.fail(key, "\"" + *v + "\" does not start with k=STEP");
    out.changedAt.push_back(k);
  }
  RunOutcome& oc = d.outcome;
  if (const std::string* e = m.find("outcome.end")) {
    // Since the outcome's words: the end, the message and the failed solves on lines of
    // their own.
    bool known = false;
    for (RunEnd end : {RunEnd::Completed, RunEnd::Stopped, RunEnd::Faulted, RunEnd::Interrupted})
      if (*e == toString(end)) oc.end = end, known = true;
    if (!known)
      r.fail("outcome.end", "\"" + *e + "\" is none of completed, stopped, faulted and interrupted");
    r.text("outcome.message", oc.message);
    if (m.find("outcome.real_time_plant")) r.onOff("outcome.real_time_plant", oc.realTimePlant);
  } else if (const std::string* e = m.find("outcome")) {
    // Logs written before: "END" or "END: MESSAGE".
    const std::string word = e->substr(0, e->find(':'));
    bool known = false;
    for (RunEnd end : {RunEnd::Completed, RunEnd::Stopped, RunEnd::Faulted})
      if (word == toString(end)) oc.end = end, known = true;
    if (!known) r.fail("outcome", "\"" + *e + "\" starts with neither completed, stopped nor faulted");
    if (const auto colon = e->find(':'); colon != std::string::npos) {
      const auto from = e->find_first_not_of(' ', colon + 1);
      oc.message = from == std::string::npos ? std::string() : e->substr(from);
    }
  }
  // The failed solves are the records' own; a log that states a count must agree with them.
  oc.failedSolves = 0;
  for (const StepRecord& rec : log.records) oc.failedSolves += rec.solve.failed() ? 1 : 0;
  oc.steps = int(log.records.size());
  if (!log.records.empty()) {
    oc.finalTime = log.records.back().t;
    oc.finalState = log.records.back().x;
    oc.finalVelocity = log.records.back().u;
    oc.lastCommand = log.records.back().u;
  }
  r.integer("outcome.steps", oc.steps);
  r.number("outcome.final_time", oc.finalTime);
  double xs[3], us[2];
  if (r.numbers("outcome.final_state", xs, 3)) oc.finalState = State(xs[0], xs[1], xs[2]);
  if (r.numbers("outcome.final_velocity", us, 2)) oc.finalVelocity = Control(us[0], us[1]);
  if (r.numbers("outcome.last_command", us, 2)) oc.lastCommand = Control(us[0], us[1]);
  return out;
}

}  // namespace wmr
