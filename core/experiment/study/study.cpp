#include "core/experiment/study/study.hpp"

#include <algorithm>
#include <thread>

#include "core/settings/scenario_document.hpp"
#include "core/experiment/study/cell_codec.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::study {

int defaultThreads() { return std::max(1, int(std::thread::hardware_concurrency())); }

std::vector<TerminalDesign> StudyConfig::designs() const {
  if (compare) return {TerminalDesign::Equality, TerminalDesign::Region};
  return {base.scenario.design};
}

int StudyConfig::cells() const {
  if (!samples.empty()) return int(samples.size());
  const double n = gridSize();
  return n > double(kMaxStudyCells) ? kMaxStudyCells + 1 : int(n);
}

double StudyConfig::gridSize() const {
  if (axes.empty()) return 0.0;
  double n = 1.0;
  for (const StudyAxis& a : axes) n *= double(a.values.size());
  return n;
}

std::vector<double> StudyConfig::valuesAt(int index) const {
  if (!samples.empty()) return samples.at(std::size_t(index));
  std::vector<double> v;
  for (const StudyAxis& a : axes) {
    const int n = int(a.values.size());
    v.push_back(a.values.at(std::size_t(index % n)));
    index /= n;
  }
  return v;
}

CellSettings StudyConfig::cell(int index) const {
  CellSettings c = base;
  const std::vector<double> v = valuesAt(index);
  // apply() cannot fail here once validate() passed: it checked every value of every axis.
  for (std::size_t k = 0; k < axes.size(); ++k) apply(c, axes[k].param, v[k]);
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
  if (c.axes.empty() || c.axes.size() > std::size_t(kMaxStudyAxes))
    throw StudyError("a study sweeps one to " + std::to_string(kMaxStudyAxes) + " parameters, not " +
                     std::to_string(c.axes.size()));
  for (std::size_t i = 0; i < c.axes.size(); ++i)
    for (std::size_t k = i + 1; k < c.axes.size(); ++k)
      if (c.axes[i].param == c.axes[k].param)
        throw StudyError((c.axes.size() == 2 ? "both axes sweep " : "two axes sweep ") +
                         std::string(info(c.axes[i].param).name) + "; sweep different parameters");
  for (const StudyAxis& a : c.axes)
    if (a.values.empty()) throw StudyError(std::string(info(a.param).name) + " has no values");
  if (c.samples.empty() && c.gridSize() > kMaxStudyCells) {
    std::string sizes;
    for (const StudyAxis& a : c.axes) sizes += (sizes.empty() ? "" : " x ") + std::to_string(a.values.size());
    throw StudyError(sizes + " cells are more than the limit of " + std::to_string(kMaxStudyCells) +
                     " (--samples draws fewer)");
  }
  if (c.samples.size() > std::size_t(kMaxStudyCells))
    throw StudyError(std::to_string(c.samples.size()) + " samples are more than the limit of " +
                     std::to_string(kMaxStudyCells));
  // Each axis's values against the base (no two parameters limit each other except N and dt
  // through a run's size, checked at the grid's corners, or at every sample, below).
  for (const StudyAxis& a : c.axes)
    for (double v : a.values) {
      CellSettings s = c.base;
      if (auto e = apply(s, a.param, v)) throw StudyError(*e);
    }
  const auto together = [&](const std::vector<double>& v) {
    CellSettings s = c.base;
    for (std::size_t k = 0; k < c.axes.size(); ++k)
      if (auto e = apply(s, c.axes[k].param, v[k])) throw StudyError(*e);
  };
  if (!c.samples.empty()) {
    for (const std::vector<double>& v : c.samples) {
      if (v.size() != c.axes.size()) throw StudyError("a sample without a value for every axis");
      together(v);
    }
  } else if (c.axes.size() > 1) {
    for (unsigned corner = 0; corner < (1u << c.axes.size()); ++corner) {
      std::vector<double> v;
      for (std::size_t k = 0; k < c.axes.size(); ++k)
        v.push_back((corner >> k) & 1u ? c.axes[k].values.back() : c.axes[k].values.front());
      together(v);
    }
  }
  const CellSettings& b = c.base;
  if (!(b.scenario.bounds.v_min <= 0.0 && b.scenario.bounds.omega_min <= 0.0))
    throw StudyError("the base scenario's bounds (21) must contain zero");
}

Study::Study(StudyConfig config, int threads) : config_(std::move(config)) {
  threads_ = threads > 0 ? threads : defaultThreads();
  // MUMPS on Ipopt 3.11 shares global state: its solves would queue on core's lock anyway.
  if (!config_.base.solver.solvesInParallel()) threads_ = 1;
}

void Study::cancel() { stop_.request_stop(); }

CellResult Study::runCell(int index, std::stop_token stop) const {
  CellResult out;
  out.index = index;
  out.column = index % config_.columns();
  out.row = index / config_.columns() % config_.rows();
  if (!config_.samples.empty()) out.column = out.row = 0;
  const CellSettings c = config_.cell(index);
  std::vector<std::unique_ptr<Simulator>> plants;
  std::vector<RunLane> lanes;
  for (TerminalDesign d : config_.designs()) {
    RunSettings lane = c;
    lane.scenario.design = d;
    plants.push_back(std::make_unique<Simulator>(lane.simulator));
    lanes.emplace_back(std::move(lane), *plants.back());
  }
  RunOptions ro;
  // The workers already keep every core busy with cells; lanes of one cell take turns (the
  // numbers do not depend on it, tests/test_lockstep.cpp).
  ro.parallelLanes = false;
  if (stop.stop_requested()) return out;
  ClosedLoopRunner runner(std::move(lanes), ro);
  std::vector<RunOutcome> outcomes;
  {
    const std::stop_callback halt(stop, [&] { runner.stop(); });
    try {
      outcomes = runner.runAll();
    } catch (const std::exception& e) {
      out.error = e.what();
    }
  }
  if (!out.error.empty()) {
    out.done = !stop.stop_requested();
    return out;
  }
  for (const RunOutcome& o : outcomes)
    if (o.end == RunEnd::Stopped) return out;  // cancelled in its middle: dropped
  for (std::size_t i = 0; i < outcomes.size(); ++i)
    out.lanes.push_back(cellMetrics(runner.scenario(int(i)), runner.records(int(i)), outcomes[i]));
  out.done = true;
  return out;
}

namespace {

bool failed(const CellResult& r) {
  if (!r.error.empty()) return true;
  for (const CellMetrics& m : r.lanes)
    if (m.run.failures > 0) return true;
  return false;
}

}  // namespace

std::vector<CellResult> Study::run(const CellCallback& onCell, const StudyWhere& where) {
  validate(config_);
  LocalTransport local(threads_);
  PointTransport& transport = where.transport ? *where.transport : local;
  const int total = config_.cells();
  std::vector<CellResult> results;
  const auto work = [this](int i, std::stop_token stop) -> std::optional<std::string> {
    const CellResult r = runCell(i, stop);
    if (!r.done) return std::nullopt;
    return encodeCell(r);
  };
  if (!transport.writer()) {
    transport.run({}, work, {}, stop_.get_token());
    return results;
  }
  results.resize(static_cast<std::size_t>(total));
  for (int i = 0; i < total; ++i) {
    CellResult& r = results[std::size_t(i)];
    r.index = i;
    r.column = config_.samples.empty() ? i % config_.columns() : 0;
    r.row = config_.samples.empty() ? i / config_.columns() % config_.rows() : 0;
  }
  StudyProgress p;
  p.total = total;
  p.workers = std::min(transport.workers(), std::max(1, total));
  std::vector<int> todo;
  if (where.journal)
    for (const auto& [i, line] : where.journal->done())
      if (i < total) {
        decodeCell(config_, line, results[std::size_t(i)]);
        ++p.done;
        p.failures += failed(results[std::size_t(i)]) ? 1 : 0;
      }
  p.resumed = p.done;
  for (int i = 0; i < total; ++i)
    if (!results[std::size_t(i)].done) todo.push_back(i);
  const auto start = std::chrono::steady_clock::now();
  // Each cell lands in its own slot, decoded from the same line the journal keeps: the
  // results do not depend on which worker ran a cell, when, or whether it was resumed.
  const PointDone done = [&](int i, const std::string& line) {
    CellResult& r = results[std::size_t(i)];
    decodeCell(config_, line, r);
    if (where.journal) where.journal->append(i, line);
    ++p.done;
    p.failures += failed(r) ? 1 : 0;
    p.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const int ran = p.done - p.resumed, left = total - p.done;
    p.etaS = left > 0 ? p.elapsedS / ran * left : 0.0;
    if (onCell) onCell(r, p);
  };
  transport.run(todo, work, done, stop_.get_token());
  return results;
}

std::string studyIdentity(const StudyConfig& c) {
  std::string s = scenarioDocumentToJson({c.base.scenario, c.base.solver, c.base.simulator});
  s += "\ncompare " + std::to_string(int(c.compare)) + " admissible " + std::to_string(int(c.keepGainsAdmissible)) +
       " substeps " + std::to_string(c.base.substeps) + " seed " + std::to_string(c.base.simulator.seed) + "\n";
  for (const StudyAxis& a : c.axes) s += a.text() + "\n";
  for (const std::vector<double>& v : c.samples)
    for (double x : v) putNumber(s, x);
  return s;
}

}  // namespace wmr::study
