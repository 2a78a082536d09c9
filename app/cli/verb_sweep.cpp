// `sweep`: a parameter study, one or more settings over a grid (or a Latin hypercube) of
// closed loops (core/experiment/study), as a CSV table, JSON and a heat map with the (17)
// boundary (of a two-parameter slice past two), on threads or MPI's ranks, with a journal.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <mutex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/cli/common.hpp"
#include "app/cli/interrupt.hpp"
#include "app/cli/figures.hpp"
#include "app/cli/progress_line.hpp"
#include "app/cli/study_run.hpp"
#include "app/cli/transport.hpp"
#include "app/cli/verbs.hpp"
#include "app/common/exit_codes.hpp"
#include "core/experiment/study/presets.hpp"
#include "core/experiment/study/study.hpp"
#include "core/experiment/study/study_io.hpp"
#include "core/experiment/study/study_slice.hpp"
#include "core/experiment/study/study_spread.hpp"
#include "core/scenario/limits.hpp"
#include "core/settings/scenario_document.hpp"
#include "core/settings/scenario_io.hpp"
#include "core/util/json_io.hpp"

namespace wmr::cli {

namespace {


// "a, b, c, ..." from core's lists, broken into lines that fit the help's column.
std::string wrapped(const std::string& list, std::size_t width = 56) {
  std::string out, line;
  std::size_t at = 0;
  while (at < list.size()) {
    std::size_t next = list.find(", ", at);
    const std::string item = list.substr(at, next == std::string::npos ? std::string::npos : next - at);
    at = next == std::string::npos ? list.size() : next + 2;
    if (!line.empty() && line.size() + 1 + item.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + item;
  }
  return out + line;
}

// What the command line gives, as parsed; checked and turned into a study by sweepOptions().
struct SweepArgs {
  std::string scenario, preset, design, metric, show, csv, png, slice;
  std::vector<std::string> params, at;
  int threads = 0, samples = 0;
  unsigned long long seed = 1;
  StudyRunArgs run;
  ParameterArgs parameters;
  bool keepAdmissible = false, json = false, quiet = false, speedup = false;
  SolverArgs solver;
  SimulatorArgs simulator;
  std::vector<CLI::Option*> simulatorOptions;  // any of them given replaces the preset's simulator
};

struct SweepOptions {
  study::StudyConfig config;
  std::string metric;
  int lane = 0;  // the design the map shows
  int threads = 0;
  std::optional<std::string> csv, png;
  bool json = false, quiet = false, speedup = false;
  // Past two axes: the slice the map shows, nothing for the default (study_slice.hpp).
  std::optional<study::Slice> slice;
  StudyRunArgs run;
};

// --slice a,b and --at c=v,...: the slice of a grid of three or more axes that --png draws.
std::optional<study::Slice> sliceOptions(const SweepArgs& a, const study::StudyConfig& c) {
  const auto axisOf = [&](const std::string& name, const char* flag) {
    const auto p = study::findParam(name);
    for (std::size_t k = 0; p && k < c.axes.size(); ++k)
      if (c.axes[k].param == *p) return int(k);
    throw UsageError(std::string(flag) + ": '" + name + "' is not a swept parameter");
  };
  if (c.axes.size() < 3) {
    if (!a.slice.empty() || !a.at.empty()) throw UsageError("--slice and --at: for three or more --param");
    return std::nullopt;
  }
  if (a.slice.empty() && a.at.empty()) return std::nullopt;
  study::Slice s{0, 1, {}};
  for (const study::StudyAxis& x : c.axes) s.at.push_back(study::nearestOnAxis(x, study::valueOf(c.base, x.param)));
  if (!a.slice.empty()) {
    const std::size_t comma = a.slice.find(',');
    if (comma == std::string::npos) throw UsageError("--slice: two swept parameters, as x,y");
    s.a = axisOf(a.slice.substr(0, comma), "--slice");
    s.b = axisOf(a.slice.substr(comma + 1), "--slice");
    if (s.a == s.b) throw UsageError("--slice: two different parameters");
  }
  for (const std::string& item : a.at) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw UsageError("--at: NAME=VALUE, not '" + item + "'");
    const int k = axisOf(item.substr(0, eq), "--at");
    char* end = nullptr;
    const double v = std::strtod(item.c_str() + eq + 1, &end);
    const auto& values = c.axes[std::size_t(k)].values;
    if (end == item.c_str() + eq + 1 || *end || std::find(values.begin(), values.end(), v) == values.end())
      throw UsageError("--at: " + item + " is not a value of the grid of " + item.substr(0, eq));
    s.at[std::size_t(k)] = v;
  }
  if (a.slice.empty()) throw UsageError("--at: give --slice too");
  return s;
}

// Every check of the verb in one place, each message naming its flag; outputs are probed
// before the first cell runs.
SweepOptions sweepOptions(const SweepArgs& a) {
  SweepOptions o;
  std::string metric = "e_mm";
  ScenarioDocument file;
  if (!a.preset.empty()) {
    if (!a.scenario.empty()) throw UsageError("--preset and --scenario: give one of them");
    const study::Preset* p = study::findPreset(a.preset);
    if (!p) throw UsageError("--preset: unknown preset '" + a.preset + "'; the presets are " + study::presetNames());
    o.config = p->config;
    metric = p->metric;
  } else {
    if (a.scenario.empty()) throw UsageError("--scenario or --preset is required");
    file = resolveScenarioDocument(a.scenario);
    o.config.base.scenario = file.scenario;
  }
  if (!a.params.empty()) o.config.axes.clear();
  for (const std::string& p : a.params) {
    try {
      o.config.axes.push_back(study::parseAxis(p));
    } catch (const study::StudyError& e) {
      throw UsageError(std::string("--param: ") + e.what());
    }
  }
  if (o.config.axes.empty()) throw UsageError("--param is required (once per axis), e.g. --param q22=log:0.5:20:16");
  if (o.config.axes.size() > std::size_t(study::kMaxStudyAxes))
    throw UsageError("--param: at most " + std::to_string(study::kMaxStudyAxes) + " axes");
  if (a.samples < 0 || a.samples > study::kMaxStudyCells)
    throw UsageError("--samples must be in [1, " + std::to_string(study::kMaxStudyCells) + "]");
  if (a.samples > 0) o.config.samples = study::latinHypercube(o.config.axes, a.samples, a.seed);

  Scenario& s = o.config.base.scenario;
  if (!a.design.empty()) {
    const auto design = designFlag(a.design, true);
    o.config.compare = !design;
    if (design) s.design = *design;
  }
  applyParameters(a.parameters, s);
  if (a.keepAdmissible) o.config.keepGainsAdmissible = true;
  if (file.simulator || std::any_of(a.simulatorOptions.begin(), a.simulatorOptions.end(),
                                    [](const CLI::Option* opt) { return opt->count() > 0; }))
    o.config.base.simulator = simulatorOptionsFrom(a.simulator, file.simulator);
  const RunChoice ro = runChoiceFrom(a.solver, file.solver);
  // A study's solves have no time limit unless one is asked for (StudyConfig::solver), here
  // or in the scenario file.
  o.config.base.solver = ro.solver;
  o.config.base.substeps = ro.substeps;
  try {
    study::validate(o.config);
  } catch (const study::StudyError& e) {
    throw UsageError(std::string("--param: ") + e.what());
  }

  o.metric = a.metric.empty() ? metric : a.metric;
  if (!study::findMetric(o.metric))
    throw UsageError("--metric: unknown metric '" + o.metric + "'; the metrics are " + study::metricNames());
  if (!a.show.empty()) {
    const auto designs = o.config.designs();
    const auto d = parseTerminalDesign(a.show);
    const auto at = d ? std::find(designs.begin(), designs.end(), *d) : designs.end();
    if (at == designs.end()) throw UsageError("--show: '" + a.show + "' is not a design this study runs");
    o.lane = int(at - designs.begin());
  }
  o.threads = a.threads;
  if (o.threads < 0 || o.threads > 256) throw UsageError("--threads must be in [0, 256] (0: every core)");
  if (!a.csv.empty()) o.csv = a.csv;
  if (!a.png.empty()) o.png = a.png;
  if (o.png && !figuresUnavailable().empty())
    throw UsageError("--png: cannot draw the map: " + figuresUnavailable() +
                     "; the CSV and --json outputs work without it");
  if (o.png && !o.config.samples.empty())
    throw UsageError("--png: a map needs a grid; --samples draws scattered points (the CSV has them all)");
  o.slice = sliceOptions(a, o.config);
  o.run = a.run;
  if (o.run.journal.empty() && o.csv) o.run.journal = *o.csv + ".journal";
  if (o.run.resume && o.run.journal.empty())
    throw UsageError("--resume: give the study's --journal FILE (or its --csv FILE, beside which it is kept)");
  o.json = a.json;
  o.quiet = a.quiet;
  o.speedup = a.speedup;
  for (const auto& [flag, path] : {std::pair{"--csv", &o.csv}, std::pair{"--png", &o.png}})
    if (*path) {
      const bool existed = std::filesystem::exists(**path);
      std::ofstream probe(**path, std::ios::app);  // appends nothing: an existing file stays
      if (!probe) throw UsageError(std::string(flag) + ": cannot write " + **path);
      probe.close();
      if (!existed) std::filesystem::remove(**path);
    }
  return o;
}

double runTimed(study::Study& st, std::vector<study::CellResult>& out, const study::Study::CellCallback& cb,
                ProgressLine& progress, const study::StudyWhere& where = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  if (st.threads() > 0 && (!where.transport || where.transport->writer()))
    progress.start(st.config().cells(), where.journal ? int(where.journal->done().size()) : 0);
  out = st.run(cb, where);
  progress.stop();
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

// Points in which every solve failed are not results of the design: the robot stood on the
// fallback. Said per design, so that a map is not read as if they were.
void reportFailedPoints(const study::StudyConfig& c, const std::vector<study::CellResult>& cells) {
  const std::vector<TerminalDesign> designs = c.designs();
  for (std::size_t lane = 0; lane < designs.size(); ++lane) {
    int failed = 0, some = 0, done = 0;
    for (const study::CellResult& r : cells) {
      if (!r.done || !r.error.empty()) continue;
      ++done;
      const study::CellMetrics& m = r.lanes.at(lane);
      if (m.verdict == RunVerdict::EverySolveFailed) ++failed;
      else if (m.run.failures > 0) ++some;
    }
    if (failed + some == 0) continue;
    std::fprintf(stderr, "%s: %d of %d points failed every solve, %d more had failed solves\n",
                 std::string(toString(designs[lane])).c_str(), failed, done, some);
  }
}

int sweep(const SweepArgs& args) {
  const SweepOptions o = sweepOptions(args);
  const study::StudyConfig& c = o.config;
  // Ctrl-C or SIGTERM cancels the running cells at their next step, from the watch's thread:
  // a study stops within a second, not when its running cells end.
  InterruptWatch interrupt;
  const std::unique_ptr<study::PointTransport> transport = makeTransport(o.threads);
  const bool writer = transport->writer();
  if (o.speedup && transport->workers() > 1 && !dynamic_cast<study::LocalTransport*>(transport.get()))
    throw UsageError("--speedup: compares thread counts in one process; under MPI time -np 1 against -np K");
  std::string axes;
  for (const study::StudyAxis& a : c.axes) axes += (axes.empty() ? "" : " x ") + a.text();
  if (!c.samples.empty()) axes += ", " + std::to_string(c.samples.size()) + " Latin hypercube samples";
  study::Study st(c, o.threads);
  const std::string where = dynamic_cast<study::LocalTransport*>(transport.get())
                                ? std::to_string(st.threads()) + (st.threads() == 1 ? " thread" : " threads")
                                : transport->describe();
  std::unique_ptr<study::Journal> journal;
  if (writer) {
    journal = openJournal(o.run, study::studyIdentity(c));
    std::fprintf(stderr, "sweeping %s, design %s, over %s: %d cells on %s\n", c.base.scenario.name.c_str(),
                 c.compare ? "compare" : std::string(toString(c.base.scenario.design)).c_str(), axes.c_str(),
                 c.cells(), where.c_str());
    if (journal && !journal->done().empty())
      std::fprintf(stderr, "resuming: %zu of %d cells done in %s\n", journal->done().size(), c.cells(),
                   journal->path().c_str());
  }
  ProgressLine progress(o.quiet || !writer, "cells");
  std::mutex runningMutex;
  study::Study* running = &st;
  interrupt.onFirst([&](int) {
    std::lock_guard lock(runningMutex);
    running->cancel();
  });
  const InterruptWatch::Forget forget(interrupt);
  const auto runOn = [&](study::Study* s) {
    std::lock_guard lock(runningMutex);
    running = s;
    if (interrupt.signal()) s->cancel();
  };
  const study::Study::CellCallback onCell = [&](const study::CellResult&, const study::StudyProgress& p) {
    progress(p);
  };
  std::vector<study::CellResult> cells, single;
  json::Ordered timing;
  double wall = 0.0;
  const study::StudyWhere at{transport.get(), journal.get()};
  if (o.speedup) {
    // The same study on one thread first, then on all of them, in one process.
    study::Study one(c, 1);
    runOn(&one);
    if (!o.quiet) std::fprintf(stderr, "on 1 thread:\n");
    const double wall1 = runTimed(one, single, onCell, progress);
    runOn(&st);
    if (!o.quiet) std::fprintf(stderr, "on %d threads:\n", st.threads());
    wall = runTimed(st, cells, onCell, progress);
    const bool same = sameNumbers(single, cells);
    std::fprintf(stderr, "wall time: %.2f s on 1 thread, %.2f s on %d threads, speed-up %.2f; "
                 "the numbers are %s\n", wall1, wall, st.threads(), wall1 / wall,
                 same ? "identical" : "NOT identical");
    timing = {{"wall_s_one_thread", wall1}, {"wall_s", wall}, {"threads", st.threads()},
              {"speedup", wall1 / wall}, {"identical", same}};
  } else {
    wall = runTimed(st, cells, onCell, progress, at);
    if (!writer) return exitcode::kOk;  // another rank writes
    std::fprintf(stderr, "%d cells in %.2f s\n", c.cells(), wall);
  }
  int done = 0;
  for (const study::CellResult& r : cells) done += r.done ? 1 : 0;
  if (done < c.cells()) {
    std::fprintf(stderr, "interrupted%s%s: %d of %d cells finished; writing those\n",
                 interrupt.signal() ? " by " : "", interrupt.signal() ? InterruptWatch::describe(interrupt.signal()) : "",
                 done, c.cells());
    sayHowToResume(journal.get());
  }
  reportFailedPoints(c, cells);

  // The map's metric against its noise floor: "constant within ..." rather than bands.
  const study::MetricInfo& metric = *study::findMetric(o.metric);
  const study::MetricSpread spread = study::spreadOf(c, cells, metric, o.lane);
  std::fprintf(stderr, "%s\n", study::spreadText(spread, metric).c_str());
  const bool withTiming = !o.run.noTiming;
  if (o.csv) {
    study::writeCsv(*o.csv, c, cells, withTiming);
    std::fprintf(stderr, "wrote %s\n", o.csv->c_str());
  }
  if (o.png && c.axes.size() > 2) {
    // A slice: the pair the user named, or the one that explains most of the metric.
    const study::Slice slice = o.slice ? *o.slice : study::defaultSlice(c, cells, metric, o.lane);
    std::string fixed;
    for (std::size_t k = 0; k < c.axes.size(); ++k)
      if (int(k) != slice.a && int(k) != slice.b)
        fixed += (fixed.empty() ? "" : ",") + std::string(study::info(c.axes[k].param).name) + "=" +
                 study::number(slice.at[k]);
    renderStudyMap(study::sliceConfig(c, slice), study::sliceCells(c, cells, slice), o.metric, o.lane, *o.png);
    std::fprintf(stderr, "wrote %s: the slice --slice %s,%s --at %s%s\n", o.png->c_str(),
                 std::string(study::info(c.axes[std::size_t(slice.a)].param).name).c_str(),
                 std::string(study::info(c.axes[std::size_t(slice.b)].param).name).c_str(), fixed.c_str(),
                 o.slice ? "" : " (the pair that explains most of the metric's variance)");
  } else if (o.png) {
    renderStudyMap(c, cells, o.metric, o.lane, *o.png);
    std::fprintf(stderr, "wrote %s\n", o.png->c_str());
  }
  if (o.json) {
    // The metric the map shows, second after the scenario.
    const json::Ordered document = study::toJson(c, cells);
    json::Ordered out;
    for (const auto& [key, value] : document.items()) {
      out[key] = value;
      if (key == "scenario") {
        out["metric"] = o.metric;
        out["metric_spread"] = study::toJson(spread);
      }
    }
    if (!timing.is_null()) out["timing"] = std::move(timing);
    std::cout << json::write(out) << "\n";
  } else if (!o.csv) {
    study::writeCsv(std::cout, c, cells, withTiming);
  }
  std::cout.flush();
  if (!std::cout) throw std::runtime_error("error while writing to stdout");
  if (interrupt.signal()) return InterruptWatch::exitCode(interrupt.signal());
  if (done < c.cells()) return exitcode::kInterrupted;
  finishJournal(std::move(journal));
  return exitcode::kOk;
}

}  // namespace

VerbAction defineSweep(CLI::App& verb) {
  auto a = std::make_shared<SweepArgs>();
  verb.add_option("--scenario", a->scenario, "catalogue name (see `scenarios`) or scenario file")
      ->type_name("NAME");
  verb.add_option("--preset", a->preset,
                  "a study that answers one of the paper's questions:\n" + wrapped(study::presetNames()) +
                      "\n(--param, --design and the rest override it)")
      ->type_name("NAME");
  // Once per axis; each occurrence takes one value, so that a stray word is an error.
  verb.add_option("--param", a->params,
                  "a swept setting, once per axis (x, y, then more). SPEC is\n"
                  "LO:HI:COUNT (evenly spaced), log:LO:HI:COUNT or V1,V2,...\n"
                  "NAME: " + wrapped(study::paramNames(), 50) + "\n"
                  "(noise: sigma in m and rad, 0 off; delay: 0 or 1;\n"
                  "accel: m/s^2)")
      ->type_name("NAME=SPEC")
      ->expected(1)
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  verb.add_option("--design", a->design,
                  terminalDesignNames() + " (default: the scenario's);\n"
                  "compare: both stabilizing designs in every cell")
      ->type_name("NAME");
  verb.add_flag("--keep-admissible", a->keepAdmissible, "move alpha and beta of each cell into (17a), (17b)");
  addParameterOptions(verb, a->parameters, "length of each run");
  verb.add_option("--metric", a->metric,
                  "the map's metric (default e_mm, or the preset's):\n" + wrapped(study::metricNames()))
      ->type_name("M");
  verb.add_option("--show", a->show, "compare: the design the map shows (default equality)")->type_name("DESIGN");
  verb.add_option("--csv", a->csv,
                  "the table (default: stdout unless --json), one row per\n"
                  "grid point and design, finished cells only")
      ->type_name("FILE");
  verb.add_option("--png", a->png, "the heat map with a colour bar and the (17) boundary")->type_name("FILE");
  verb.add_flag("--json", a->json, "print the study as JSON");
  verb.add_option("--threads", a->threads,
                  "worker threads (default 0: every core; under mpirun or\n"
                  "srun one per rank); the numbers do not depend on it")
      ->type_name("N");
  verb.add_flag("--speedup", a->speedup,
                "run the study on one thread, then on --threads, and\n"
                "report both wall times and their ratio");
  verb.add_option("--samples", a->samples,
                  "a seeded Latin hypercube of N points over the axes'\n"
                  "ranges instead of their full grid")
      ->type_name("N");
  verb.add_option("--seed", a->seed, "seed of --samples (default 1)")->type_name("S");
  verb.add_option("--slice", a->slice,
                  "three or more --param: the pair --png draws (default:\n"
                  "the pair that explains most of the metric's variance)")
      ->type_name("X,Y");
  verb.add_option("--at", a->at,
                  "the other axes' values of that slice (default: the\n"
                  "grid values nearest the scenario's)")
      ->type_name("NAME=V,...")
      ->delimiter(',');
  addStudyRunOptions(verb, a->run, "cells");
  verb.add_flag("--quiet", a->quiet, "no progress lines on stderr");
  addSolverOptions(verb, a->solver, "solver tolerance (default 1e-6)");
  a->solver.rows.option("time_limit")->description(
      "wall-clock limit per solve (default: none, so that the\n"
      "numbers do not depend on the machine's load)");
  addSimulatorOptions(verb, a->simulator);
  for (const char* name : {"--sim-noise", "--sim-delay", "--sim-accel", "--sim-slip", "--sim-quantize", "--sim-seed"})
    a->simulatorOptions.push_back(verb.get_option(name));
  verb.footer(
      "Give --scenario and one or more --param, or --preset (its own axes, which --param\n"
      "replaces). Ctrl-C stops the study and writes the cells finished so far (exit 130);\n"
      "--resume with the same command runs the others. `mpirun -np K wmr-nmpc-cli sweep ...`\n"
      "spreads the cells over K ranks; rank 0 writes the same rows as one process.");
  return [a] { return sweep(*a); };
}

}  // namespace wmr::cli
