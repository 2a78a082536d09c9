#pragma once
// One closed-loop step as the runner records it and streams it to observers.
#include <string>

#include "core/model/types.hpp"
#include "core/control/step_result.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/reference/reference.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr {

struct StepRecord {
  int k = 0;              // step index
  double t = 0.0;         // s since the start of the run
  State x = State::Zero();  // measured state at t (heading continuous)
  ReferenceSample ref;    // x_r(t) and u_r(t)
  ErrorState xe = ErrorState::Zero();  // (3) at t, theta_e wrapped to (-pi, pi]
  Control u = Control::Zero();  // control applied over [t, t + dt): finite, inside (21)
  // The link (docs/robot.md, "Timing of the link"): how old x was when the step began and
  // the plant's estimated measurement period, s (0 on the simulator); the state the NMPC
  // planned from, x itself unless the pose was carried through its age and the delay.
  double poseAge = 0.0, period = 0.0;
  State predicted = State::Zero();
  StepResult solve;       // the NMPC's plan and statistics
  // The first step solved by a controller that a paused run's edit put in place
  // (ClosedLoopRunner::changeController): its solve is a cold start.
  bool controllerChanged = false;
};

// A controller changed mid-run: from step k (at t) on, the lane solves (7) with
// `scenario`'s design, N, Q, R, alpha, beta, and with `solver`.
struct ControllerChange {
  int k = 0;
  double t = 0.0;
  Scenario scenario;
  SolverSettings solver;
};

// How a run ended, as the runner saw it; RunVerdict (run_verdict.hpp) says what that means.
enum class RunEnd { Completed, Stopped, Faulted, Interrupted };
const char* toString(RunEnd e);

struct RunOutcome {
  RunEnd end = RunEnd::Completed;
  std::string message;   // why it stopped or faulted
  int steps = 0;
  int failedSolves = 0;  // steps whose control was a fallback (StepResult::failed)
  bool realTimePlant = false;  // a robot: its fault is a lost robot
  double finalTime = 0.0;
  State finalState = State::Zero();     // the last measurement that the plant gave
  Control finalVelocity = Control::Zero();  // its velocity: measured, or the last command when unknown
  Control lastCommand = Control::Zero();    // the last control sent to the plant (inside (21))
};

}  // namespace wmr
