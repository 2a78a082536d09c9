#pragma once
// The paper's figures of merit (Table I and section V) computed from a recorded run.
#include <memory>
#include <string>
#include <vector>

#include "core/experiment/step_record.hpp"
#include "core/reference/reference.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr {

// Median, percentiles and extremes of a sample.
struct Summary {
  int count = 0;
  double mean = 0.0, median = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};
Summary summarize(std::vector<double> values);

struct RunMetrics {
  // Final error state (3) at the end of the run, theta_e wrapped: Table I's x_e.
  ErrorState finalError = ErrorState::Zero();
  double finalPositionError = 0.0;  // m, |(x_e, y_e)|
  Control finalVelocity = Control::Zero();
  // Computation per step C (ms) and Ipopt iterations.
  Summary solveMs;
  Summary iterations;
  // Control energy gamma = sum_k ||u_k||^2 dt (Table I).
  double gamma = 0.0;
  int steps = 0;
  int deadlineMisses = 0;  // steps whose solve took longer than dt
  int failures = 0;        // steps that fell back to the previous plan or a stop
  bool controlsInsideBounds = true;  // every applied control inside (21)
  // Steps whose plan (the controller's first control, StepResult::u, before the runner's
  // clamp) left (21) by more than kPlanBoundTolerance: the solver's own promise, which the
  // clamp would otherwise hide. Zero for a correct controller.
  int plansOutsideBounds = 0;

  // Tracking: the time after which the position and orientation errors stay within their
  // steady-state bands (1.5 x their 95th percentile over the second half of the run), and
  // the largest errors from then on.
  bool tracking = false;
  double settlingTime = 0.0;     // s
  double positionBand = 0.0;     // m, max |(x_e, y_e)| after settling
  double orientationBand = 0.0;  // rad, max |theta_e| after settling
};

// How far past (21) a plan may lie and still count as inside: Ipopt relaxes its bounds by
// 1e-8 relative (bound_relax_factor) and stops at a tolerance; m/s and rad/s.
inline constexpr double kPlanBoundTolerance = 1e-6;

RunMetrics computeMetrics(const Scenario& scenario, const std::vector<StepRecord>& records,
                          const RunOutcome& outcome);

// The metrics of a run added up step by step: what computeMetrics does for a whole record,
// for a run whose records are not kept (RunOptions::keepRecords). It keeps 12 bytes a step
// (C and the iterations, whose median and percentiles need them all), 16 more for tracking
// (the errors that the settling time is computed from), and sums the rest as it goes.
class MetricsAccumulator {
 public:
  explicit MetricsAccumulator(const Scenario& scenario);
  void add(const StepRecord& r);
  RunMetrics finish(const RunOutcome& outcome) const;

 private:
  double dt_;
  InputBounds bounds_;
  std::shared_ptr<const Reference> ref_;
  bool tracking_;
  RunMetrics sums_;  // gamma, steps, deadline misses, failures, bounds
  std::vector<double> solveMs_;
  std::vector<int> iterations_;
  std::vector<double> positionError_, headingError_;  // tracking only
};

// A run that "completed" while its solves failed did not do what the design promises: the
// warning that says so, in the same words in the CLI and the app; empty when every solve
// succeeded.
std::string failureWarning(const RunMetrics& m);

}  // namespace wmr
