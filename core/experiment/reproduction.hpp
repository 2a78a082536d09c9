#pragma once
// The paper's section V, reproduced: every catalogued experiment under every design on
// the ideal simulator, with Table I, the tracking summary and one CSV log per run.
#include <functional>
#include <string>
#include <vector>

#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"

namespace wmr {

struct ReproducedRun {
  Scenario scenario;  // with the design of this run
  RunOutcome outcome;
  RunMetrics metrics;
  std::vector<StepRecord> records;
  std::string logFile;  // relative to the output directory
};

struct Reproduction {
  std::vector<ReproducedRun> runs;
  SolverSettings solver;  // what solved every run: the tables say so
};

// Which solver made the tables, its limits, and the runs whose solves failed, in words.
std::string reproductionProvenance(const Reproduction& r);

// Ipopt's tolerance of a reproduction unless the user sets one. The terminal-region stall is
// sensitive to where inside its tolerance a solve stops: at Ipopt's 1e-6 the region design
// on parallel-270 ended at y_e = -7.2 mm on Ipopt 3.11 and -0.37 mm on 3.14; from 1e-8 on both
// versions agree with each other and with any tighter tolerance (docs/reproduction.md).
inline constexpr double kReproductionTolerance = 1e-8;

// Runs the 10 cases x 3 designs, each with `how`'s solver and substeps on the ideal
// simulator (its scenario and simulator are the cases'). `progress(done, total, run)` is
// called after each run.
Reproduction reproducePaper(const RunSettings& how, const RunOptions& loop,
                            const std::function<void(int, int, const ReproducedRun&)>& progress);

// Creates `dir` and `dir`/logs and checks that they can be written; throws
// std::runtime_error saying why not. reproduce calls it before the first run.
void prepareReproductionDir(const std::string& dir);

// Writes table1.md, table1.csv, tracking.md, tracking.csv and logs/*.csv under `dir`
// (created when missing). Throws std::runtime_error naming the file that failed. With
// `how` (the program, its version and the run options), each log starts with its run's
// metadata (docs/log-format.md), so that the app can open it.
void writeReproduction(const Reproduction& r, const std::string& dir);
struct RunDescription;
void writeReproduction(const Reproduction& r, const std::string& dir, const RunDescription& how);

std::string table1Markdown(const Reproduction& r);
std::string table1Csv(const Reproduction& r);
std::string trackingMarkdown(const Reproduction& r);

}  // namespace wmr
