#pragma once
// Receives a run as it happens. Called on the runner's thread: an observer that feeds a
// GUI must hand the data over (for example through a queued signal) and return quickly.
#include <string>

#include "core/experiment/step_record.hpp"
#include "core/scenario/scenario.hpp"

namespace wmr {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void onRunStarted(const Scenario& /*scenario*/, const std::string& /*plantName*/) {}
  virtual void onStep(const StepRecord& /*record*/) {}
  virtual void onRunFinished(const RunOutcome& /*outcome*/) {}
};

}  // namespace wmr
