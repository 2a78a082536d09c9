#include "core/experiment/study/study_metrics.hpp"

#include <cmath>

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
}  // namespace

const std::vector<MetricInfo>& metrics() {
  static const std::vector<MetricInfo> list = {
      {"e_mm", "final |e| = |(x_e, y_e)| (mm)", false,
       [](const CellMetrics& c) { return mm(c.run.finalPositionError); }},
      {"xe_mm", "final x_e (mm)", false, [](const CellMetrics& c) { return mm(c.run.finalError(0)); }},
      {"ye_mm", "final y_e (mm)", false, [](const CellMetrics& c) { return mm(c.run.finalError(1)); }},
      {"abs_ye_mm", "final |y_e| (mm)", false,
       [](const CellMetrics& c) { return mm(std::abs(c.run.finalError(1))); }},
      {"theta_e", "final theta_e (rad)", false, [](const CellMetrics& c) { return c.run.finalError(2); }},
      {"gamma", "control energy gamma (m^2/s + rad^2/s)", false,
       [](const CellMetrics& c) { return c.run.gamma; }},
      {"failures", "failed solves (steps)", false, [](const CellMetrics& c) { return double(c.run.failures); }},
      {"iterations", "iterations per step (median)", false,
       [](const CellMetrics& c) { return c.run.iterations.median; }},
      {"at_rest", "at rest at the end (1 yes, 0 no)", false,
       [](const CellMetrics& c) { return c.atRest ? 1.0 : 0.0; }},
      {"margin_17a", "margin of (17a)", false, [](const CellMetrics& c) { return c.conditions.c17a.margin; }},
      {"margin_17b", "margin of (17b)", false, [](const CellMetrics& c) { return c.conditions.c17b.margin; }},
      {"c_median_ms", "C per step, median (ms)", true, [](const CellMetrics& c) { return c.run.solveMs.median; }},
      {"c_p99_ms", "C per step, p99 (ms)", true, [](const CellMetrics& c) { return c.run.solveMs.p99; }},
      {"deadline_misses", "deadline misses (steps)", true,
       [](const CellMetrics& c) { return double(c.run.deadlineMisses); }},
  };
  return list;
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
