#include "core/experiment/study/study_metrics.hpp"

#include <cmath>
#include <limits>

namespace wmr::study {

CellMetrics cellMetrics(const Scenario& s, const std::vector<StepRecord>& records,
                        const RunOutcome& outcome) {
  CellMetrics c;
  c.design = s.design;
  c.end = outcome.end;
  c.verdict = verdictOf(outcome);
  c.run = computeMetrics(s, records, outcome);
  c.atRest = std::abs(c.run.finalVelocity(0)) < kRestSpeed &&
             std::abs(c.run.finalVelocity(1)) < kRestSpeed;
  c.conditions = checkStability(s.weights, s.gains);
  return c;
}

namespace {

double mm(double m) { return m * 1000.0; }

// The solver's tolerance bounds the residuals of the plans in the states' units, metres and
// radians; a closed loop's final error inherits that accuracy (an equality design ends
// 1e-10 mm from the goal, cell after cell, by rounding alone): 1000 mm per unit of
// tolerance for the lengths in mm, 1 rad for theta_e, and the same order for gamma, which
// integrates controls solved to that accuracy.
constexpr double kMmPerTolerance = 1000.0;

}  // namespace

const std::vector<MetricInfo>& metrics() {
  static const std::vector<MetricInfo> list = {
      {"e_mm", "final |e| = |(x_e, y_e)| (mm)", "mm", false, kMmPerTolerance,
       [](const CellMetrics& c) { return mm(c.run.finalPositionError); }},
      {"xe_mm", "final x_e (mm)", "mm", false, kMmPerTolerance,
       [](const CellMetrics& c) { return mm(c.run.finalError(0)); }},
      {"ye_mm", "final y_e (mm)", "mm", false, kMmPerTolerance,
       [](const CellMetrics& c) { return mm(c.run.finalError(1)); }},
      {"abs_ye_mm", "final |y_e| (mm)", "mm", false, kMmPerTolerance,
       [](const CellMetrics& c) { return mm(std::abs(c.run.finalError(1))); }},
      {"theta_e", "final theta_e (rad)", "rad", false, 1.0,
       [](const CellMetrics& c) { return c.run.finalError(2); }},
      {"gamma", "control energy gamma (m^2/s + rad^2/s)", "", false, 1.0,
       [](const CellMetrics& c) { return c.run.gamma; }},
      {"failures", "failed solves (steps)", "steps", false, 0.0,
       [](const CellMetrics& c) { return double(c.run.failures); }},
      {"iterations", "iterations per step (median)", "", false, 0.0,
       [](const CellMetrics& c) { return c.run.iterations.median; }},
      {"at_rest", "at rest at the end (1 yes, 0 no)", "", false, 0.0,
       [](const CellMetrics& c) { return c.atRest ? 1.0 : 0.0; }},
      {"margin_17a", "margin of (17a)", "", false, 0.0,
       [](const CellMetrics& c) { return c.conditions.c17a.margin; }},
      {"margin_17b", "margin of (17b)", "", false, 0.0,
       [](const CellMetrics& c) { return c.conditions.c17b.margin; }},
      {"c_median_ms", "C per step, median (ms)", "ms", true, 0.0,
       [](const CellMetrics& c) { return c.run.solveMs.median; }},
      {"c_p99_ms", "C per step, p99 (ms)", "ms", true, 0.0,
       [](const CellMetrics& c) { return c.run.solveMs.p99; }},
      {"deadline_misses", "deadline misses (steps)", "steps", true, 0.0,
       [](const CellMetrics& c) { return double(c.run.deadlineMisses); }},
  };
  return list;
}

double noiseFloor(const MetricInfo& m, double tolerance, double magnitude) {
  // 16 ulps of the values' size: rounding of sums that are the same in exact arithmetic.
  return m.perTolerance * tolerance + 16.0 * std::numeric_limits<double>::epsilon() * std::abs(magnitude);
}

const MetricInfo* findMetric(std::string_view name) {
  for (const MetricInfo& m : metrics())
    if (m.name == name) return &m;
  return nullptr;
}

std::string metricNames() {
  std::string out;
  for (const MetricInfo& m : metrics()) {
    if (!out.empty()) out += ", ";
    out += m.name;
  }
  return out;
}

}  // namespace wmr::study
