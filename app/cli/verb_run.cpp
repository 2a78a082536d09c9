// `run`: one closed-loop experiment on the embedded simulator (or a robot), metrics at the end.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "app/cli/args.hpp"
#include "app/cli/common.hpp"
#include "app/cli/verbs.hpp"
#include "core/experiment/csv_log.hpp"
#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::cli {

namespace {

// Prints a line every 5 s of simulated time, but never more than one a second and never
// less than one every 3 s of wall-clock time, so that any run longer than a few seconds
// shows it is alive and how far it is, and a fast one does not flood the terminal.
class Progress final : public RunObserver {
 public:
  Progress(bool quiet, int steps) : quiet_(quiet), steps_(steps) {}
  void onStep(const StepRecord& r) override {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - last_).count();
    const bool first = r.k == 0;
    if (!first && !(r.t + 1e-9 >= next_ && wall >= 1.0) && wall < 3.0) return;
    next_ = r.t + 5.0;
    last_ = now;
    std::fprintf(stderr, "  t=%5.1f s  step %d/%d (%3.0f %%)  x=(%6.3f, %6.3f, %6.3f)  |e|=%.4f m  %s  %.2f ms\n",
                 r.t, r.k + 1, steps_, 100.0 * (r.k + 1) / std::max(1, steps_), r.x(0), r.x(1), r.x(2),
                 std::hypot(r.xe(0), r.xe(1)), toString(r.solve.status), r.solve.solveMs);
  }

 private:
  bool quiet_;
  int steps_;
  double next_ = 0.0;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

int runVerb(const std::vector<std::string>& argv) {
  Args args(argv, withSimulatorOptions({"scenario", "design", "N", "dt", "duration", "csv", "speed",
                                        "tol", "max-iter", "substeps", "ipopt-print", "linear-solver", "time-limit", "ipopt-options", "robot"}),
            withSimulatorFlags({"paced", "quiet", "json"}));
  Scenario s = scenarioFromArgs(args);
  const SimulatorOptions simOptions = simulatorOptionsFromArgs(args);
  RunOptions ro = runOptionsFromArgs(args);

  // Every output is checked before the first step: for a robot run, the robot would
  // already have driven when a write fails afterwards.
  bool csvCreated = false;
  if (auto path = args.value("csv")) {
    csvCreated = !std::filesystem::exists(*path);
    std::ofstream probe(*path, std::ios::app);  // appends nothing: an existing log stays
    if (!probe) throw UsageError("--csv: cannot write " + *path);
  }

  std::unique_ptr<Plant> plant = makePlant(args, s, simOptions);
  ClosedLoopRunner runner(s, *plant, ro);
  Progress progress(args.flag("quiet") || args.flag("json"), s.steps());
  runner.addObserver(&progress);
  std::fprintf(stderr, "running %s, design %s, on %s\n", s.name.c_str(),
               std::string(toString(s.design)).c_str(), plant->name().c_str());
  const RunOutcome out = runner.run();
  if (out.end == RunEnd::Faulted) std::fprintf(stderr, "fault: %s\n", out.message.c_str());
  if (out.end == RunEnd::Faulted && out.steps == 0) {
    // The plant never started (an unreachable robot, say): there are no metrics to report.
    std::fprintf(stderr, "no step was run; nothing written\n");
    std::error_code ignored;
    if (csvCreated) std::filesystem::remove(*args.value("csv"), ignored);
    return 3;
  }
  const RunMetrics m = computeMetrics(s, runner.records(), out);
  if (auto path = args.value("csv")) writeCsvLog(*path, runner.records());
  if (args.flag("json")) {
    std::cout << json::write(metricsToJson(s, out, m)) << "\n";
  } else {
    printMetrics(std::cout, s, out, m);
  }
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing the metrics to stdout");
  return out.end == RunEnd::Faulted ? 3 : 0;
}

}  // namespace wmr::cli
