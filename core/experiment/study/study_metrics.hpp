#pragma once
// What a study keeps of each closed loop, and the metrics a map can show.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/stability/conditions.hpp"

namespace wmr::study {

// One design's run in one cell.
struct CellMetrics {
  TerminalDesign design = TerminalDesign::Equality;
  RunEnd end = RunEnd::Completed;
  RunVerdict verdict = RunVerdict::Completed;  // what the end means: every solve failed, say
  RunMetrics run;          // final error, gamma, C, iterations, failures, deadline misses
  bool atRest = false;     // |v| and |omega| at the end below kRestSpeed
  StabilityReport conditions;  // (17a), (17b) and their margins for the cell's Q, R, alpha, beta
};

// Below this speed (m/s and rad/s) a robot counts as at rest at the end of a run.
inline constexpr double kRestSpeed = 1e-3;

CellMetrics cellMetrics(const Scenario& s, const std::vector<StepRecord>& records,
                        const RunOutcome& outcome);

// A metric a map can show.
struct MetricInfo {
  std::string_view name;   // as --metric spells it
  std::string_view label;  // with its unit, for the colour bar
  std::string_view unit;   // as a caption prints it after a number; "" for a pure number
  // Depends on the wall clock (C, deadline misses): not part of a study's determinism.
  bool timing = false;
  // The metric's noise floor per unit of the solver's tolerance (SolverSettings::tolerance),
  // in the metric's unit: two cells closer than that differ by what the solver leaves
  // unsolved, not by their settings. 0 for values that are exact (counts, flags, the
  // closed forms of (17)) or read off the wall clock.
  double perTolerance = 0.0;
  double (*value)(const CellMetrics&);
};

const std::vector<MetricInfo>& metrics();
// The noise floor of `m` for a solver of tolerance `tolerance`, at values of size
// `magnitude` (a few ulps of it absorb the rounding of exact metrics too).
double noiseFloor(const MetricInfo& m, double tolerance, double magnitude);
const MetricInfo* findMetric(std::string_view name);
std::string metricNames();

}  // namespace wmr::study
