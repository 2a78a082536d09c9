#pragma once
// Everything one controller step produces: the control to apply, the predicted horizon, and
// the solver's statistics. The runner records it, the GUI plots it.
#include <optional>
#include <string>
#include <vector>

#include "core/model/types.hpp"
#include "core/problem/region_membership.hpp"

namespace wmr {

enum class SolveStatus {
  Solved,             // converged to the tolerance
  SolvedAcceptable,   // stopped at the solver's acceptable tolerance
  Infeasible,         // local infeasibility (for example a terminal equality out of reach)
  IterationLimit,
  TimeLimit,
  NumericalError,     // NaN/Inf in evaluation, restoration failure, linear solver trouble
  InvalidProblem,     // the problem could not be set up (bad weights, bad measurement)
};
const char* toString(SolveStatus s);

struct StepResult {
  Control u = Control::Zero();  // to apply now: finite and inside (21), always
  SolveStatus status = SolveStatus::InvalidProblem;
  bool success() const {
    return status == SolveStatus::Solved || status == SolveStatus::SolvedAcceptable;
  }
  // When the solve failed: where `u` came from.
  enum class Fallback { None, PreviousPlan, Stop } fallback = Fallback::None;
  // A failed solve is one whose control is a fallback: its plan is not a solution, and
  // nothing in it (cost, terminal error, membership of (18)) is a result. The one test of
  // it for the metrics, the logs and every view; FallbackPlan::apply drops all three.
  bool failed() const { return fallback != Fallback::None; }
  std::string message;  // the solver's status in words, or why the problem was refused

  // The plan, N + 1 states and N controls in the world frame, and its error states (3);
  // empty for a failed step (FallbackPlan::apply), whose last iterate is no plan.
  std::vector<State> predictedStates;
  std::vector<Control> predictedControls;
  std::vector<ErrorState> predictedErrors;
  std::vector<State> referenceStates;  // x_r at t + k dt, heading unwrapped to the robot's

  std::optional<double> cost;        // J of (7) (+ (12) for the region design); none if failed
  int iterations = 0;
  double solveMs = 0.0;              // wall-clock time of the solve
  // Real-time iteration: the preparation of the next step's Newton system, done after this
  // step's control was known (solveMs is then the feedback alone, the measurement's wait).
  double prepareMs = 0.0;
  double constraintViolation = 0.0;  // max |continuity/terminal| violation of the plan
  std::optional<RegionMembership> terminalRegion;  // (18) at x_e(t+T); none if failed
};

}  // namespace wmr
