#include "core/experiment/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>

#include "core/model/unicycle.hpp"

namespace wmr {

namespace {

// Linear interpolation between order statistics (the "type 7" quantile of R and numpy).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const double pos = q * (sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Summary summarize(std::vector<double> v) {
  Summary s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / v.size();
  s.median = quantile(v, 0.5);
  s.p95 = quantile(v, 0.95);
  s.p99 = quantile(v, 0.99);
  s.max = v.back();
  return s;
}

RunMetrics computeMetrics(const Scenario& scenario, const std::vector<StepRecord>& records,
                          const RunOutcome& outcome) {
  RunMetrics m;
  m.steps = static_cast<int>(records.size());
  const std::unique_ptr<Reference> ref = scenario.reference.make();
  m.finalError = errorState(outcome.finalState, ref->at(outcome.finalTime).pose());
  m.finalPositionError = std::hypot(m.finalError(0), m.finalError(1));
  m.finalVelocity = outcome.finalVelocity;

  std::vector<double> ms, its;
  for (const StepRecord& r : records) {
    ms.push_back(r.solve.solveMs);
    its.push_back(r.solve.iterations);
    m.gamma += r.u.squaredNorm() * scenario.dt;
    if (r.solve.solveMs > scenario.dt * 1000.0) ++m.deadlineMisses;
    if (r.solve.failed()) ++m.failures;
    if (!r.u.allFinite() || !scenario.bounds.contains(r.u)) m.controlsInsideBounds = false;
  }
  m.solveMs = summarize(ms);
  m.iterations = summarize(its);

  m.tracking = !ref->isStationary();
  if (m.tracking && records.size() >= 4) {
    // The settling time is computed from the run itself: the steady state is the second
    // half of the run, its band 1.5 times the 95th percentile of the error there (with a
    // resolution floor), and the run has settled once position and orientation errors
    // stay inside their bands for good.
    const std::size_t n = records.size();
    std::vector<double> pos(n), ang(n);
    for (std::size_t i = 0; i < n; ++i) {
      pos[i] = std::hypot(records[i].xe(0), records[i].xe(1));
      ang[i] = std::abs(records[i].xe(2));
    }
    const auto settledFrom = [n](const std::vector<double>& e, double floor) {
      const std::vector<double> tail(e.begin() + n / 2, e.end());
      const double band = std::max(1.5 * summarize(tail).p95, floor);
      std::size_t i = n;
      while (i > 0 && e[i - 1] <= band) --i;
      return i;
    };
    const std::size_t settle =
        std::min(n - 1, std::max(settledFrom(pos, 5e-4), settledFrom(ang, 2e-3)));
    m.settlingTime = records[settle].t;
    for (std::size_t i = settle; i < n; ++i) {
      m.positionBand = std::max(m.positionBand, pos[i]);
      m.orientationBand = std::max(m.orientationBand, ang[i]);
    }
  }
  return m;
}

std::string failureWarning(const RunMetrics& m) {
  if (m.failures == 0) return {};
  const std::string counts = std::to_string(m.failures) + " of " + std::to_string(m.steps);
  if (m.failures >= m.steps)
    return "every solve failed (" + counts + "): the robot got the fallback (a stop) all "
           "run long, not the design's control";
  return counts + " solves failed: those steps applied the previous plan's control or a stop";
}

}  // namespace wmr
