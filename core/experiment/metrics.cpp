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
  MetricsAccumulator a(scenario);
  for (const StepRecord& r : records) a.add(r);
  return a.finish(outcome);
}

MetricsAccumulator::MetricsAccumulator(const Scenario& scenario)
    : dt_(scenario.dt), bounds_(scenario.bounds), ref_(scenario.reference.make()),
      tracking_(!ref_->isStationary()) {}

void MetricsAccumulator::add(const StepRecord& r) {
  ++sums_.steps;
  sums_.gamma += r.u.squaredNorm() * dt_;
  if (r.solve.solveMs > dt_ * 1000.0) ++sums_.deadlineMisses;
  if (r.solve.failed()) ++sums_.failures;
  if (!r.u.allFinite() || !bounds_.contains(r.u)) sums_.controlsInsideBounds = false;
  if (!r.solve.u.allFinite() || !bounds_.contains(r.solve.u, kPlanBoundTolerance))
    ++sums_.plansOutsideBounds;
  solveMs_.push_back(r.solve.solveMs);
  iterations_.push_back(r.solve.iterations);
  if (tracking_) {
    positionError_.push_back(std::hypot(r.xe(0), r.xe(1)));
    headingError_.push_back(std::abs(r.xe(2)));
  }
}

RunMetrics MetricsAccumulator::finish(const RunOutcome& outcome) const {
  RunMetrics m = sums_;
  m.finalError = errorState(outcome.finalState, ref_->at(outcome.finalTime).pose());
  m.finalPositionError = std::hypot(m.finalError(0), m.finalError(1));
  m.finalVelocity = outcome.finalVelocity;
  m.solveMs = summarize(solveMs_);
  m.iterations = summarize(std::vector<double>(iterations_.begin(), iterations_.end()));

  m.tracking = tracking_;
  const std::size_t n = positionError_.size();
  if (m.tracking && n >= 4) {
    // The settling time is computed from the run itself: the steady state is the second
    // half of the run, its band 1.5 times the 95th percentile of the error there (with a
    // resolution floor), and the run has settled once position and orientation errors
    // stay inside their bands for good.
    const auto settledFrom = [n](const std::vector<double>& e, double floor) {
      const std::vector<double> tail(e.begin() + std::ptrdiff_t(n / 2), e.end());
      const double band = std::max(1.5 * summarize(tail).p95, floor);
      std::size_t i = n;
      while (i > 0 && e[i - 1] <= band) --i;
      return i;
    };
    const std::size_t settle =
        std::min(n - 1, std::max(settledFrom(positionError_, 5e-4), settledFrom(headingError_, 2e-3)));
    m.settlingTime = double(settle) * dt_;  // the runner's t = k dt
    for (std::size_t i = settle; i < n; ++i) {
      m.positionBand = std::max(m.positionBand, positionError_[i]);
      m.orientationBand = std::max(m.orientationBand, headingError_[i]);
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
