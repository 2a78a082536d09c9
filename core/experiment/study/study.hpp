#pragma once
// A parameter study: one scenario, a design (or the equality and region designs side by
// side), one or more swept parameters, and a closed loop for every point of their grid (or
// of a seeded Latin hypercube over their ranges, study_sampling.hpp).
// The paper's questions are about regions of parameter space (which alpha and beta make the
// terminal region stabilizing, how short N can be before the terminal equality becomes
// infeasible, where the region design stalls); a study answers one in a single view.
//
// The cells run where a PointTransport puts them (this process's threads, or MPI's ranks),
// each cell its own simulator and controller, so a cell's numbers are those of the same
// settings run alone, whatever the worker count or the order the cells finish in (the timing
// metrics C and deadline misses excepted). Each finished cell crosses as one line of text
// (cell_codec.hpp), which a Journal keeps for a resume.
// Threads: run() blocks its caller while the workers run and calls back from them, one
// call at a time; cancel() from any other thread.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/experiment/runner.hpp"
#include "core/experiment/study/journal.hpp"
#include "core/experiment/study/point_pool.hpp"
#include "core/experiment/study/param_spec.hpp"
#include "core/experiment/study/study_metrics.hpp"

namespace wmr::study {

struct StudyConfig {
  // The settings every cell starts from: the scenario, the simulator, and the solver and
  // substeps every cell keeps. No wall-clock limit per solve unless one is set (a study
  // never keeps a real-time schedule): a cell's numbers must not depend on how busy the
  // machine is. The timing metrics still say what a real-time loop would have seen.
  CellSettings base;
  bool compare = false;     // each cell runs equality and region in lock step
  std::vector<StudyAxis> axes;  // x, y, then the others (kMaxStudyAxes at most)
  // The points of a Latin hypercube, one value per axis each (study_sampling.hpp); empty:
  // the full grid of the axes' values.
  std::vector<std::vector<double>> samples;
  // Each cell's alpha and beta moved to the nearest point of their admissible intervals of
  // (17a) and (17b) for that cell's Q and R (left alone where already inside, or where no
  // value is admissible): a sweep of the weights that keeps the design stabilizing.
  bool keepGainsAdmissible = false;

  // The designs of a cell, in lane order.
  std::vector<TerminalDesign> designs() const;
  int columns() const { return axes.empty() ? 0 : int(axes[0].values.size()); }
  int rows() const { return axes.size() > 1 ? int(axes[1].values.size()) : 1; }
  int cells() const;
  // The grid's points: the product of the axes' sizes (as a double: it may be past int).
  double gridSize() const;
  // The axes' values at cell `index`: on the grid the first axis varies fastest (two axes:
  // index = row * columns + column), or the sample's.
  std::vector<double> valuesAt(int index) const;
  // Cell `index` as a scenario and simulator, design set (the first design's in compare mode).
  CellSettings cell(int index) const;
};

// StudyConfig::keepGainsAdmissible for one cell's weights and gains.
void keepAdmissible(const Weights& w, TerminalGains& g);

inline constexpr int kMaxStudyAxes = 8;

// Checks a study before any cell runs: one to kMaxStudyAxes axes on different parameters, at most
// kMaxStudyCells cells, every cell's settings valid for the base scenario (a goal swept on a
// tracking scenario, a run too long at some N). Throws StudyError naming what is wrong.
void validate(const StudyConfig& c);

struct CellResult {
  int index = -1, column = 0, row = 0;
  bool done = false;            // ran to its end (not cancelled)
  std::string error;            // the cell could not run (its controller refused the settings)
  std::vector<CellMetrics> lanes;  // one per design, in StudyConfig::designs() order
};

struct StudyProgress {
  int done = 0, total = 0;  // `done` counts the cells read back from a journal too
  double elapsedS = 0.0;  // wall time since the study started, when `done` last changed
  // Estimated remaining wall time at elapsedS: the cells left at this run's rate so far. No
  // basis (0) before the first cell of this run finishes.
  double etaS = 0.0;
  int workers = 1;
  int resumed = 0;   // cells of `done` read back from the journal
  int failures = 0;  // done cells with a failed solve or an error (any design)

  bool estimated() const { return done > resumed; }
  // Cells of this run per second.
  double rate() const { return elapsedS > 0.0 ? (done - resumed) / elapsedS : 0.0; }
  // The estimate carried on to `nowS` seconds after the start (a clock that ticks between
  // cells); nothing before the first cell finished.
  std::optional<double> remainingAt(double nowS) const {
    if (!estimated()) return std::nullopt;
    return std::max(0.0, elapsedS + etaS - nowS);
  }
};

// Where a study's cells run (default: this process's threads) and the journal that keeps
// them (default: none). A journal's cells are not run again.
struct StudyWhere {
  PointTransport* transport = nullptr;
  Journal* journal = nullptr;
};

class Study {
 public:
  // threads <= 0: every core (std::thread::hardware_concurrency()). A solver that cannot
  // solve in parallel (SolverSettings::solvesInParallel()) gets one thread whatever is asked.
  explicit Study(StudyConfig config, int threads = 0);

  const StudyConfig& config() const { return config_; }
  int threads() const { return threads_; }

  // Called after each cell, from the worker that ran it, one call at a time.
  using CellCallback = std::function<void(const CellResult&, const StudyProgress&)>;
  // Runs every cell (blocking); returns them all in index order, the cancelled ones with
  // done = false. Validates first (StudyError). On a process that is not the transport's
  // writer it serves the writer and returns nothing.
  std::vector<CellResult> run(const CellCallback& onCell = {}, const StudyWhere& where = {});
  // From any thread: no new cell starts, the running ones stop at their next step and are
  // dropped; the finished ones are kept.
  void cancel();
  bool cancelled() const { return stop_.stop_requested(); }

  // One cell, stopped at its next step by `stop` (then done = false).
  CellResult runCell(int index, std::stop_token stop) const;

 private:
  StudyConfig config_;
  int threads_;
  std::stop_source stop_;
};

// A text that names what defines a study's cells (scenario, simulator, solver, designs,
// axes or samples), for its journal's fingerprint.
std::string studyIdentity(const StudyConfig& c);

// The threads a study gets by default: every core.
int defaultThreads();

}  // namespace wmr::study
