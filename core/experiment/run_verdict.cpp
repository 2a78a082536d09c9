#include "core/experiment/run_verdict.hpp"

namespace wmr {

RunVerdict verdictOf(const RunOutcome& o) {
  switch (o.end) {
    case RunEnd::Faulted:
      if (o.steps == 0) return o.realTimePlant ? RunVerdict::CouldNotConnect : RunVerdict::CouldNotStart;
      return o.realTimePlant ? RunVerdict::LostRobot : RunVerdict::Faulted;
    case RunEnd::Stopped: return RunVerdict::Stopped;
    case RunEnd::Completed: break;
  }
  if (o.steps > 0 && o.failedSolves >= o.steps) return RunVerdict::EverySolveFailed;
  return o.failedSolves > 0 ? RunVerdict::CompletedWithFailedSolves : RunVerdict::Completed;
}

const char* key(RunVerdict v) {
  switch (v) {
    case RunVerdict::Completed: return "completed";
    case RunVerdict::CompletedWithFailedSolves: return "completed_with_failed_solves";
    case RunVerdict::EverySolveFailed: return "every_solve_failed";
    case RunVerdict::Stopped: return "stopped";
    case RunVerdict::LostRobot: return "lost_robot";
    case RunVerdict::CouldNotConnect: return "could_not_connect";
    case RunVerdict::Faulted: return "faulted";
    case RunVerdict::CouldNotStart: return "could_not_start";
  }
  return "unknown";
}

namespace {

std::string failedSolves(const RunOutcome& o) {
  const std::string n = std::to_string(o.failedSolves);
  return n + (o.failedSolves == 1 ? " failed solve" : " failed solves") + " (of " +
         std::to_string(o.steps) + ")";
}

std::string withMessage(std::string words, const RunOutcome& o) {
  if (!o.message.empty()) words += ": " + o.message;
  return words;
}

}  // namespace

std::string describeOutcome(const RunOutcome& o) {
  const RunVerdict v = verdictOf(o);
  switch (v) {
    case RunVerdict::Completed: return "completed";
    case RunVerdict::CompletedWithFailedSolves: return "completed with " + failedSolves(o);
    case RunVerdict::EverySolveFailed:
      return "failed: every solve failed (" + std::to_string(o.failedSolves) + " of " +
             std::to_string(o.steps) + ")";
    case RunVerdict::Stopped: {
      // The runner's message is "stopped by the user"; a stopped run still tells how its
      // solves went, since the user may have stopped it for that reason.
      std::string words = "stopped by the user";
      if (o.steps > 0 && o.failedSolves >= o.steps) words += ", every solve failed";
      else if (o.failedSolves > 0) words += ", " + failedSolves(o);
      return words;
    }
    case RunVerdict::LostRobot: return withMessage("lost the robot", o);
    case RunVerdict::CouldNotConnect: return withMessage("could not connect", o);
    case RunVerdict::Faulted: return withMessage("faulted", o);
    case RunVerdict::CouldNotStart: return withMessage("could not start", o);
  }
  return "unknown";
}

bool controlFailed(const RunOutcome& o) {
  const RunVerdict v = verdictOf(o);
  return v == RunVerdict::EverySolveFailed || v == RunVerdict::CouldNotConnect ||
         v == RunVerdict::CouldNotStart;
}

}  // namespace wmr
