// `sweep`: a parameter study, one or two settings over a grid of closed loops
// (core/experiment/study), as a CSV table, JSON and a heat map with the (17) boundary.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "app/cli/args.hpp"
#include "app/cli/common.hpp"
#include "app/cli/figures.hpp"
#include "app/cli/verbs.hpp"
#include "core/experiment/study/presets.hpp"
#include "core/experiment/study/study.hpp"
#include "core/experiment/study/study_io.hpp"
#include "core/scenario/limits.hpp"
#include "core/scenario/scenario_io.hpp"

namespace wmr::cli {

namespace {

std::atomic<bool> interrupted{false};
extern "C" void onInterrupt(int) { interrupted = true; }

struct SweepOptions {
  study::StudyConfig config;
  std::string metric;
  int lane = 0;  // the design the map shows
  int threads = 0;
  std::optional<std::string> csv, png;
  bool json = false, quiet = false, speedup = false;
};

// Every option of the verb in one place. --param may repeat, which Args does not keep, so
// its occurrences are taken out first.
SweepOptions parseSweep(std::vector<std::string> argv) {
  std::vector<std::string> params;
  for (std::size_t i = 0; i < argv.size();) {
    if (argv[i] == "--param") {
      if (i + 1 >= argv.size()) throw UsageError("--param needs a value, NAME=SPEC");
      params.push_back(argv[i + 1]);
      argv.erase(argv.begin() + long(i), argv.begin() + long(i) + 2);
    } else if (argv[i].rfind("--param=", 0) == 0) {
      params.push_back(argv[i].substr(8));
      argv.erase(argv.begin() + long(i));
    } else {
      ++i;
    }
  }
  Args args(argv,
            withSimulatorOptions({"scenario", "preset", "design", "N", "dt", "duration", "metric", "show",
                                  "csv", "png", "threads", "tol", "max-iter", "substeps", "solver",
                                  "linear-solver", "time-limit", "ipopt-options"}),
            withSimulatorFlags({"json", "quiet", "keep-admissible", "speedup"}));
  SweepOptions o;
  std::string metric = "e_mm";
  if (auto name = args.value("preset")) {
    if (args.value("scenario")) throw UsageError("--preset and --scenario: give one of them");
    const study::Preset* p = study::findPreset(*name);
    if (!p) throw UsageError("--preset: unknown preset '" + *name + "'; the presets are " + study::presetNames());
    o.config = p->config;
    metric = p->metric;
  } else {
    o.config.base.scenario = resolveScenario(args.require("scenario"));
  }
  if (!params.empty()) o.config.axes.clear();
  for (const std::string& p : params) {
    try {
      o.config.axes.push_back(study::parseAxis(p));
    } catch (const study::StudyError& e) {
      throw UsageError(std::string("--param: ") + e.what());
    }
  }
  if (o.config.axes.empty()) throw UsageError("--param is required (once or twice), e.g. --param q22=log:0.5:20:16");
  if (o.config.axes.size() > 2) throw UsageError("--param: at most two, one per axis of the map");

  Scenario& s = o.config.base.scenario;
  if (auto d = args.value("design")) {
    o.config.compare = *d == "compare";
    if (!o.config.compare) {
      const auto design = parseTerminalDesign(*d);
      if (!design) throw UsageError("--design must be equality, region, none or compare, got '" + *d + "'");
      s.design = *design;
    }
  }
  s.N = args.integer("N", s.N);
  if (!limits::kN.contains(s.N)) throw UsageError("--N must be in " + limits::kN.text());
  s.dt = args.number("dt", s.dt);
  if (!limits::kDt.contains(s.dt)) throw UsageError("--dt must be in " + limits::kDt.text() + " s");
  s.duration = args.number("duration", s.duration);
  if (!limits::kDuration.contains(s.duration))
    throw UsageError("--duration must be in " + limits::kDuration.text() + " s");
  if (args.flag("keep-admissible")) o.config.keepGainsAdmissible = true;
  if (args.value("sim-seed") || args.flag("sim-noise") || args.flag("sim-delay") || args.flag("sim-accel") ||
      args.flag("sim-slip") || args.flag("sim-quantize"))
    o.config.base.simulator = simulatorOptionsFromArgs(args);
  const RunOptions ro = runOptionsFromArgs(args);
  const double timeLimit = o.config.solver.timeLimit;
  o.config.solver = ro.solver;
  // A study's solves have no time limit unless one is asked for (StudyConfig::solver).
  if (!args.value("time-limit")) o.config.solver.timeLimit = timeLimit;
  o.config.substeps = ro.substeps;
  try {
    study::validate(o.config);
  } catch (const study::StudyError& e) {
    throw UsageError(std::string("--param: ") + e.what());
  }

  o.metric = args.value("metric").value_or(metric);
  if (!study::findMetric(o.metric))
    throw UsageError("--metric: unknown metric '" + o.metric + "'; the metrics are " + study::metricNames());
  if (auto show = args.value("show")) {
    const auto designs = o.config.designs();
    const auto d = parseTerminalDesign(*show);
    const auto at = d ? std::find(designs.begin(), designs.end(), *d) : designs.end();
    if (at == designs.end()) throw UsageError("--show: '" + *show + "' is not a design this study runs");
    o.lane = int(at - designs.begin());
  }
  o.threads = args.integer("threads", 0);
  if (o.threads < 0 || o.threads > 256) throw UsageError("--threads must be in [0, 256] (0: every core)");
  o.csv = args.value("csv");
  o.png = args.value("png");
  if (o.png && !figuresUnavailable().empty())
    throw UsageError("--png: cannot draw the map: " + figuresUnavailable() +
                     "; the CSV and --json outputs work without it");
  o.json = args.flag("json");
  o.quiet = args.flag("quiet");
  o.speedup = args.flag("speedup");
  // Outputs checked before the first cell runs.
  for (const auto* path : {&o.csv, &o.png})
    if (*path) {
      const bool existed = std::filesystem::exists(**path);
      std::ofstream probe(**path, std::ios::app);
      if (!probe) throw UsageError("cannot write " + **path);
      probe.close();
      if (!existed) std::filesystem::remove(**path);
    }
  return o;
}

// One line per cell while the cells are slow, at most two a second when they are fast.
class ProgressLine {
 public:
  explicit ProgressLine(bool quiet) : quiet_(quiet) {}
  void operator()(const study::StudyProgress& p) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    if (p.done < p.total && now - last_ < std::chrono::milliseconds(500)) return;
    last_ = now;
    std::fprintf(stderr, "  %d/%d cells (%3.0f %%)  %.1f s elapsed, about %.1f s left\n", p.done, p.total,
                 100.0 * p.done / p.total, p.elapsedS, p.etaS);
  }

 private:
  bool quiet_;
  std::chrono::steady_clock::time_point last_{};
};

double runTimed(study::Study& st, std::vector<study::CellResult>& out, const study::Study::CellCallback& cb) {
  const auto t0 = std::chrono::steady_clock::now();
  out = st.run(cb);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The numbers that do not depend on the clock, for the --speedup check.
bool sameNumbers(const std::vector<study::CellResult>& a, const std::vector<study::CellResult>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].done != b[i].done || a[i].error != b[i].error || a[i].lanes.size() != b[i].lanes.size())
      return false;
    for (std::size_t l = 0; l < a[i].lanes.size(); ++l)
      for (const study::MetricInfo& m : study::metrics())
        if (!m.timing && m.value(a[i].lanes[l]) != m.value(b[i].lanes[l])) return false;
  }
  return true;
}

}  // namespace

int sweepVerb(const std::vector<std::string>& argv) {
  const SweepOptions o = parseSweep(argv);
  const study::StudyConfig& c = o.config;
  std::string axes;
  for (const study::StudyAxis& a : c.axes) axes += (axes.empty() ? "" : " x ") + a.text();
  study::Study st(c, o.threads);
  std::fprintf(stderr, "sweeping %s, design %s, over %s: %d cells on %d thread%s\n",
               c.base.scenario.name.c_str(),
               c.compare ? "compare" : std::string(toString(c.base.scenario.design)).c_str(), axes.c_str(),
               c.cells(), st.threads(), st.threads() == 1 ? "" : "s");
  ProgressLine progress(o.quiet);
  study::Study* running = &st;
  const study::Study::CellCallback onCell = [&](const study::CellResult&, const study::StudyProgress& p) {
    progress(p);
    if (interrupted) running->cancel();
  };
  const auto previous = std::signal(SIGINT, onInterrupt);
  std::vector<study::CellResult> cells, single;
  json::Object timing;
  double wall = 0.0;
  if (o.speedup) {
    // The same study on one thread first, then on all of them, in one process.
    study::Study one(c, 1);
    running = &one;
    if (!o.quiet) std::fprintf(stderr, "on 1 thread:\n");
    const double wall1 = runTimed(one, single, onCell);
    running = &st;
    if (!o.quiet) std::fprintf(stderr, "on %d threads:\n", st.threads());
    wall = runTimed(st, cells, onCell);
    const bool same = sameNumbers(single, cells);
    std::fprintf(stderr, "wall time: %.2f s on 1 thread, %.2f s on %d threads, speed-up %.2f; "
                 "the numbers are %s\n", wall1, wall, st.threads(), wall1 / wall,
                 same ? "identical" : "NOT identical");
    timing = {{"wall_s_one_thread", wall1}, {"wall_s", wall}, {"threads", st.threads()},
              {"speedup", wall1 / wall}, {"identical", same}};
  } else {
    wall = runTimed(st, cells, onCell);
    std::fprintf(stderr, "%d cells in %.2f s\n", c.cells(), wall);
  }
  std::signal(SIGINT, previous);
  int done = 0;
  for (const study::CellResult& r : cells) done += r.done ? 1 : 0;
  if (done < c.cells())
    std::fprintf(stderr, "interrupted: %d of %d cells finished; writing those\n", done, c.cells());

  if (o.csv) {
    study::writeCsv(*o.csv, c, cells);
    std::fprintf(stderr, "wrote %s\n", o.csv->c_str());
  }
  if (o.png) {
    renderStudyMap(c, cells, o.metric, o.lane, *o.png);
    std::fprintf(stderr, "wrote %s\n", o.png->c_str());
  }
  if (o.json) {
    json::Value v = study::toJson(c, cells);
    json::Object obj = v.asObject();
    obj.emplace(obj.begin() + 1, "metric", o.metric);
    if (!timing.empty()) obj.emplace_back("timing", timing);
    std::cout << json::write(obj) << "\n";
  } else if (!o.csv) {
    study::writeCsv(std::cout, c, cells);
  }
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing to stdout");
  return done < c.cells() ? 130 : 0;
}

}  // namespace wmr::cli
