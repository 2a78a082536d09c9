// `run`: one closed-loop experiment on the embedded simulator (or a robot), metrics at the
// end; with --design compare, the equality and region designs as two lanes in lock step.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/common.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/verbs.hpp"
#include "app/common/exit_codes.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/experiment/csv_log_stream.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/run_metadata.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/experiment/metrics_json.hpp"
#include "core/experiment/runner.hpp"
#include "core/experiment/sample_recorder.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/simulation/simulator.hpp"
#include "core/util/number_text.hpp"
#include "core/util/version.hpp"

namespace wmr::cli {

namespace {

// "[equality] ": which lane a line of compare mode is about.
std::string laneTag(const Scenario& s) {
  std::string tag = "[";
  tag += toString(s.design);
  tag += "] ";
  return tag;
}

// Prints a line every 5 s of simulated time, but never more than one a second and never
// less than one every 3 s of wall-clock time, so that any run longer than a few seconds
// shows it is alive and how far it is, and a fast one does not flood the terminal. Each
// lane keeps its own clock; in lock step they print at the same steps.
class Progress final : public RunObserver {
 public:
  Progress(bool quiet, const std::vector<Scenario>& lanes) : quiet_(quiet) {
    for (const Scenario& s : lanes)
      lanes_.push_back({s.steps(), lanes.size() > 1 ? laneTag(s) : std::string()});
  }
  void onStep(int lane, const StepRecord& r) override {
    if (quiet_) return;
    Lane& l = lanes_.at(std::size_t(lane));
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - l.last).count();
    const bool first = r.k == 0;
    if (!first && !(r.t + 1e-9 >= l.next && wall >= 1.0) && wall < 3.0) return;
    l.next = r.t + 5.0;
    l.last = now;
    std::fprintf(stderr, "  %st=%5s s  step %d/%d (%3.0f %%)  x=(%6s, %6s, %6s)  |e|=%s m  %s  %s ms\n",
                 l.prefix.c_str(), fixedText(r.t, 1).c_str(), r.k + 1, l.steps,
                 100.0 * (r.k + 1) / std::max(1, l.steps), fixedText(r.x(0), 3).c_str(),
                 fixedText(r.x(1), 3).c_str(), fixedText(r.x(2), 3).c_str(),
                 fixedText(std::hypot(r.xe(0), r.xe(1)), 4).c_str(), toString(r.solve.status),
                 millisecondsText(r.solve.solveMs).c_str());
  }

 private:
  struct Lane {
    int steps;
    std::string prefix;
    double next = 0.0;
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
  };
  bool quiet_;
  std::vector<Lane> lanes_;
};

// A lane's log in compare mode: FILE with "-DESIGN" before its extension (run.csv ->
// run-equality.csv), as the GUI's Export CSV names them.
std::string lanePath(const std::string& path, const Scenario& s, bool several) {
  if (!several) return path;
  const std::filesystem::path p(path);
  std::filesystem::path out = p.parent_path() / p.stem();
  out += "-";
  out += std::string(toString(s.design));
  out += p.extension();
  return out.string();
}

struct RunArgs {
  ScenarioArgs scenario;
  SolverArgs solver;
  SimulatorArgs simulator;
  LinkArgs link;
  std::string robot, csv;
  bool json = false, quiet = false;
};

// --predict-delay auto: the robot connected and at rest, a step command timed (docs/robot.md,
// "Measuring a robot's delay"); the run's reset() then starts from where it stands.
double measureDelay(Plant& plant, const Scenario& s) {
  auto* robot = dynamic_cast<pioneer::PioneerPlant*>(&plant);
  if (!robot) throw UsageError("--predict-delay auto needs --robot");
  const Measurement m = robot->reset(s.start);
  if (!m.ok) throw pioneer::PioneerError(m.error);
  const double d = robot->measureCommandDelay();
  std::fprintf(stderr, "measured command delay: %s s\n", fixedText(d, 3).c_str());
  return d;
}

int run(const RunArgs& args) {
  // Before the robot link's thread and the runner's workers start: they inherit the mask.
  InterruptWatch interrupt;
  // The file's solver and simulator settings (a file saved by the app has them) are where
  // runChoiceFrom and simulatorOptionsFrom start; the flags given override them.
  const ScenarioDocument file = resolveScenarioDocument(args.scenario.scenario);
  const std::vector<Scenario> scenarios = scenariosFrom(args.scenario, file.scenario);
  const bool several = scenarios.size() > 1;
  if (several && !args.robot.empty())
    throw UsageError("--design compare runs two designs at once, which one robot cannot: "
                     "run each design on its own");
  const SimulatorOptions simOptions = simulatorOptionsFrom(args.simulator, file.simulator);
  RunChoice ro = runChoiceFrom(args.solver, file.solver);
  // A robot keeps a real-time schedule: its solves keep the real-time limit (the runner
  // does the same for any real-time plant; set here so that the log says it).
  if (!args.robot.empty()) ro.solver.realTime = true;
  const bool onRobot = !args.robot.empty();
  LinkSettings link = linkSettingsFrom(args.link, onRobot);
  ro.loop.link = link.link;

  // Every output is checked before the first step (for a robot run, the robot would
  // already have driven when a write fails afterwards), without opening it: a FIFO would
  // block until its reader comes, and an existing log is replaced only at the first record.
  std::vector<std::string> csvPaths;
  if (!args.csv.empty()) {
    for (const Scenario& s : scenarios) {
      const std::string file = lanePath(args.csv, s, several);
      try {
        checkLogPath(file);
      } catch (const std::exception& e) {
        throw UsageError(std::string("--csv: ") + e.what());
      }
      csvPaths.push_back(file);
    }
  }
  // The log streams every record and the metrics keep 64 bytes a step: memory stays flat
  // however long the run.
  ro.loop.keepRecords = false;

  // Each lane its own plant, so that the designs never share state.
  std::vector<std::unique_ptr<Plant>> plants;
  std::vector<RunLane> lanes;
  for (const Scenario& s : scenarios) {
    plants.push_back(makePlant(args.robot, s, simOptions, link.packetGrid));
    lanes.emplace_back(ro.lane(s, simOptions), *plants.back());
  }
  if (link.measureDelay) {
    try {
      ro.loop.link.delay = measureDelay(*plants.front(), scenarios.front());
    } catch (const pioneer::PioneerError& e) {
      plants.front()->stop();
      std::fprintf(stderr, "could not measure the robot's command delay: %s\n", e.what());
      return exitcode::kRobotFault;
    }
  }
  ClosedLoopRunner runner(std::move(lanes), ro.loop);
  SampleRecorder samples(scenarios);
  runner.addObserver(&samples);
  std::vector<std::unique_ptr<CsvLogStream>> logs;
  for (std::size_t i = 0; i < csvPaths.size(); ++i) {
    // The log says what produced it (docs/log-format.md), so that the app can open it.
    // The lane's settings, whole, as the log records them.
    RunDescription d;
    d.app = "wmr-nmpc-cli";
    d.version = kVersion;
    d.settings = runner.settings(int(i));  // as the lane starts
    d.simulated = !onRobot;
    Plant* plant = plants[i].get();
    const ClosedLoopRunner* r = &runner;
    logs.push_back(std::make_unique<CsvLogStream>(int(i), csvPaths[i], [d, plant, link, onRobot, r,
                                                                         i](const RunOutcome& o) {
      RunDescription ended = d;
      ended.plant = plant->name();
      ended.outcome = o;
      ended.link = describeLink(link, onRobot, r->predictionDelay(int(i)));
      return runMetadata(ended);
    }));
    runner.addObserver(logs.back().get());
  }
  // The first signal ends the run as interrupted: the robot stops (zero, ENABLE 0, CLOSE) and
  // the log is finished; a second exits at once, after the robot's stop commands.
  interrupt.onFirst([&runner](int sig) { runner.interrupt(InterruptWatch::describe(sig)); });
  interrupt.onSecond([&plants] {
    for (const auto& p : plants) p->shutdown();
  });
  const InterruptWatch::Forget forget(interrupt);  // before the runner and the plants go
  if (const int sig = interrupt.signal()) runner.interrupt(InterruptWatch::describe(sig));
  Progress progress(args.quiet || args.json, scenarios);
  runner.addObserver(&progress);
  for (std::size_t i = 0; i < scenarios.size(); ++i)
    std::fprintf(stderr, "running %s, design %s, on %s\n", scenarios[i].name.c_str(),
                 std::string(toString(scenarios[i].design)).c_str(), plants[i]->name().c_str());
  if (several) std::fprintf(stderr, "the designs run in lock step, one step of each at a time\n");
  const std::vector<RunOutcome> outs = runner.runAll();

  bool faulted = false, anyStep = false, controlFailedAnywhere = false;
  for (std::size_t i = 0; i < outs.size(); ++i) {
    if (outs[i].end == RunEnd::Faulted) {
      faulted = true;
      std::fprintf(stderr, "%s%s\n", several ? laneTag(scenarios[i]).c_str() : "",
                   describeOutcome(outs[i]).c_str());
    }
    anyStep = anyStep || hasMetrics(outs[i]);
    controlFailedAnywhere = controlFailedAnywhere || controlFailed(outs[i]);
  }
  for (const auto& log : logs)
    if (!log->error().empty()) throw std::runtime_error(log->error());
  if (faulted && !anyStep) {
    // The plant never started (an unreachable robot, say): there are no metrics to report,
    // and no log was written (an existing file is as it was).
    std::fprintf(stderr, "no step was run; nothing written\n");
    return exitcode::kRobotFault;
  }
  json::Ordered byDesign = json::Ordered::object();
  for (std::size_t i = 0; i < outs.size(); ++i) {
    const Scenario& s = scenarios[i];
    const RunMetrics m = samples.metrics(int(i), outs[i]);
    if (args.json) {
      json::Ordered j = metricsToJson(s, outs[i], m);
      j["depends_on_machine"] = ro.solver.dependsOnMachine();
      j["time_limit_s"] = ro.solver.dependsOnMachine() ? json::Ordered(ro.solver.wallClockLimit(s.dt)) : json::Ordered();
      if (several) byDesign[std::string(toString(s.design))] = std::move(j);
      else std::cout << json::write(j) << "\n";
    } else {
      printMetrics(std::cout, s, outs[i], m, ro.solver);
    }
  }
  if (several && args.json) std::cout << json::write(byDesign) << "\n";
  if (several && !csvPaths.empty())
    for (const std::string& f : csvPaths) std::fprintf(stderr, "wrote %s\n", f.c_str());
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing the metrics to stdout");
  if (const int sig = interrupt.signal()) return InterruptWatch::exitCode(sig);
  if (faulted) return exitcode::kRobotFault;
  return controlFailedAnywhere ? exitcode::kControlFailed : exitcode::kOk;
}

}  // namespace

VerbAction defineRun(CLI::App& verb) {
  auto a = std::make_shared<RunArgs>();
  addScenarioOptions(verb, a->scenario, true);
  verb.add_option("--robot", a->robot,
                  "run on a Pioneer (or MobileSim, AMRISim, pioneer-emu) at\n"
                  "tcp:HOST[:PORT] (port 8101 by default) or serial:DEVICE[:BAUD]\n"
                  "instead of the embedded simulator; paced by the robot")
      ->type_name("ADDRESS");
  verb.add_option("--csv", a->csv,
                  "write the step log; compare: one file per design, FILE with\n"
                  "-equality or -region before its extension (run-equality.csv)")
      ->type_name("FILE");
  verb.add_flag("--json", a->json,
                "print the metrics as JSON; compare: an object per design,\n"
                "keyed by design ({\"equality\": {...}, \"region\": {...}})");
  verb.add_flag("--quiet", a->quiet, "no progress lines");
  addPacingOptions(verb, a->solver);
  addSolverOptions(verb, a->solver, "solver tolerance (default 1e-6)");
  addSimulatorOptions(verb, a->simulator);
  addLinkOptions(verb, a->link);
  verb.footer("Exits with 69 when the robot cannot be reached or faults during the run, and\n"
              "with 1 when every solve failed (the robot drove on the fallback, a stop).");
  return [a] { return run(*a); };
}

}  // namespace wmr::cli
