#pragma once
// Receives a run as it happens, lane by lane (a lane is one closed loop of the run: compare
// mode has one per design; `lane` is its index in the order the runner was given them).
// Called on the runner's thread, one call at a time and in lane order, even when the lanes
// solve in parallel: an observer needs no lock of its own, but one that feeds a GUI must hand
// the data over (for example through a queued signal) and return quickly.
#include <string>

#include "core/experiment/step_record.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // Once per lane, before any plant is reset.
  virtual void onRunStarted(int /*lane*/, const Scenario& /*scenario*/,
                            const std::string& /*plantName*/) {}
  // A lane's controller changed (ClosedLoopRunner::changeController): before the onStep of
  // the change's step, the first that the new controller solves.
  virtual void onControllerChanged(int /*lane*/, const ControllerChange& /*change*/) {}
  // Every step of every lane, before its control is applied to the lane's plant.
  virtual void onStep(int /*lane*/, const StepRecord& /*record*/) {}
  // When that lane ends: a lane that faults or completes early reports before the others.
  virtual void onRunFinished(int /*lane*/, const RunOutcome& /*outcome*/) {}
};

}  // namespace wmr
