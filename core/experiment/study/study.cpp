#include "core/experiment/study/study.hpp"

#include <algorithm>
#include <thread>

#include "core/simulation/simulator.hpp"

namespace wmr::study {

int defaultThreads() { return std::max(1, int(std::thread::hardware_concurrency())); }

std::vector<TerminalDesign> StudyConfig::designs() const {
  if (compare) return {TerminalDesign::Equality, TerminalDesign::Region};
  return {base.scenario.design};
}

CellSettings StudyConfig::cell(int index) const {
  CellSettings c = base;
  const int cols = columns();
  const int col = index % cols, row = index / cols;
  // apply() cannot fail here once validate() passed: it checked every value of every axis.
  apply(c, axes[0].param, axes[0].values.at(std::size_t(col)));
  if (axes.size() > 1) apply(c, axes[1].param, axes[1].values.at(std::size_t(row)));
  c.scenario.design = designs().front();
  if (keepGainsAdmissible) keepAdmissible(c.scenario.weights, c.scenario.gains);
  return c;
}

void keepAdmissible(const Weights& w, TerminalGains& g) {
  const StabilityReport r = checkStability(w, g);
  if (!r.valid()) return;
  if (!r.alphaInterval.empty) g.alpha = r.alphaInterval.nearest(g.alpha);
  if (!r.betaInterval.empty) g.beta = r.betaInterval.nearest(g.beta);
}

void validate(const StudyConfig& c) {
  if (c.axes.empty() || c.axes.size() > 2)
    throw StudyError("a study sweeps one or two parameters, not " + std::to_string(c.axes.size()));
  if (c.axes.size() == 2 && c.axes[0].param == c.axes[1].param)
    throw StudyError("both axes sweep " + std::string(info(c.axes[0].param).name) +
                     "; sweep two different parameters");
  for (const StudyAxis& a : c.axes)
    if (a.values.empty()) throw StudyError(std::string(info(a.param).name) + " has no values");
  if (double(c.columns()) * c.rows() > kMaxStudyCells)
    throw StudyError(std::to_string(c.columns()) + " x " + std::to_string(c.rows()) +
                     " cells are more than the limit of " + std::to_string(kMaxStudyCells));
  // Each axis's values against the base (the other axis at its own values cannot make
  // them wrong: no two parameters limit each other except N and dt through a run's size,
  // checked at the extremes below).
  for (const StudyAxis& a : c.axes)
    for (double v : a.values) {
      CellSettings s = c.base;
      if (auto e = apply(s, a.param, v)) throw StudyError(*e);
    }
  if (c.axes.size() == 2)
    for (double v0 : {c.axes[0].values.front(), c.axes[0].values.back()})
      for (double v1 : {c.axes[1].values.front(), c.axes[1].values.back()}) {
        CellSettings s = c.base;
        apply(s, c.axes[0].param, v0);
        if (auto e = apply(s, c.axes[1].param, v1)) throw StudyError(*e);
      }
  const CellSettings& b = c.base;
  if (!(b.scenario.bounds.vMin <= 0.0 && b.scenario.bounds.omegaMin <= 0.0))
    throw StudyError("the base scenario's bounds (21) must contain zero");
}

Study::Study(StudyConfig config, int threads) : config_(std::move(config)) {
  threads_ = threads > 0 ? threads : defaultThreads();
  // MUMPS on Ipopt 3.11 shares global state: its solves would queue on core's lock anyway.
  if (!config_.solver.solvesInParallel()) threads_ = 1;
}

void Study::cancel() {
  cancel_ = true;
  std::lock_guard lock(activeMutex_);
  for (ClosedLoopRunner* r : active_)
    if (r) r->stop();
}

CellResult Study::runCell(int index, int worker) {
  CellResult out;
  out.index = index;
  out.column = index % config_.columns();
  out.row = index / config_.columns();
  const CellSettings c = config_.cell(index);
  std::vector<Scenario> lanesScenarios;
  for (TerminalDesign d : config_.designs()) {
    lanesScenarios.push_back(c.scenario);
    lanesScenarios.back().design = d;
  }
  std::vector<std::unique_ptr<Simulator>> plants;
  std::vector<RunLane> lanes;
  for (const Scenario& s : lanesScenarios) {
    plants.push_back(std::make_unique<Simulator>(c.simulator));
    lanes.emplace_back(s, *plants.back());
  }
  RunOptions ro;
  ro.solver = config_.solver;
  ro.substeps = config_.substeps;
  // The pool already keeps every core busy with cells; lanes of one cell take turns (the
  // numbers do not depend on it, tests/test_lockstep.cpp).
  ro.parallelLanes = false;
  ClosedLoopRunner runner(std::move(lanes), ro);
  {
    std::lock_guard lock(activeMutex_);
    if (cancel_) return out;
    active_[std::size_t(worker)] = &runner;
  }
  std::vector<RunOutcome> outcomes;
  try {
    outcomes = runner.runAll();
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  {
    std::lock_guard lock(activeMutex_);
    active_[std::size_t(worker)] = nullptr;
  }
  if (!out.error.empty()) {
    out.done = !cancel_;
    return out;
  }
  for (const RunOutcome& o : outcomes)
    if (o.end == RunEnd::Stopped) return out;  // cancelled in its middle: dropped
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    out.lanes.push_back(cellMetrics(lanesScenarios[i], runner.records(int(i)), outcomes[i]));
  out.done = true;
  return out;
}

std::vector<CellResult> Study::run(const CellCallback& onCell) {
  validate(config_);
  const int total = config_.cells();
  std::vector<CellResult> results(static_cast<std::size_t>(total));
  for (int i = 0; i < total; ++i) {
    results[std::size_t(i)].index = i;
    results[std::size_t(i)].column = i % config_.columns();
    results[std::size_t(i)].row = i / config_.columns();
  }
  const int workers = std::min(threads_, total);
  active_.assign(std::size_t(workers), nullptr);
  std::atomic<int> next{0};
  std::mutex reportMutex;
  int done = 0;
  double cellSeconds = 0.0;  // the finished cells' wall time, summed
  const auto start = std::chrono::steady_clock::now();
  std::exception_ptr failure;

  // Cells are handed out in index order; each lands in its own slot, so the result does not
  // depend on which worker ran it or when.
  const auto work = [&](int worker) {
    while (!cancel_) {
      const int i = next++;
      if (i >= total) return;
      CellResult r;
      const auto cellStart = std::chrono::steady_clock::now();
      try {
        r = runCell(i, worker);
      } catch (...) {
        std::lock_guard lock(reportMutex);
        if (!failure) failure = std::current_exception();
        cancel();
        return;
      }
      std::lock_guard lock(reportMutex);
      if (!r.done) continue;
      const auto now = std::chrono::steady_clock::now();
      results[std::size_t(i)] = std::move(r);
      ++done;
      cellSeconds += std::chrono::duration<double>(now - cellStart).count();
      StudyProgress p;
      p.done = done;
      p.total = total;
      p.workers = workers;
      p.elapsedS = std::chrono::duration<double>(now - start).count();
      // The cells left, each of the mean wall time so far, on the workers that still have
      // one (the running ones' progress unknown: the estimate errs long by less than a cell).
      const int left = total - done;
      p.etaS = left > 0 ? cellSeconds / done * left / std::min(workers, left) : 0.0;
      if (onCell) onCell(results[std::size_t(i)], p);
    }
  };
  std::vector<std::jthread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  pool.clear();  // joins
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace wmr::study
