#pragma once
// What a run's outcome means, in the words that every output uses: the CLI's summary, its
// JSON, the CSV log's metadata, the app's metrics table, status bar and exported figures.
// A run is only "completed" when its controller controlled it: a run in which every solve
// failed drove on fallbacks (a stop), and says so.
#include <string>

#include "core/experiment/step_record.hpp"

namespace wmr {

enum class RunVerdict {
  Completed,                  // to its end, every solve solved
  CompletedWithFailedSolves,  // to its end, some steps on a fallback
  EverySolveFailed,           // every step on a fallback: the design did not control it
  Stopped,                    // by the user (Esc, Stop, the GUI's reset)
  LostRobot,                  // a robot's link failed during the run
  CouldNotConnect,            // a robot that never answered: no step ran
  Faulted,                    // a simulated plant's fault during the run
  CouldNotStart,              // a simulated plant that refused its start: no step ran
};

RunVerdict verdictOf(const RunOutcome& o);
// The stable key of JSON's "end" and the log's outcome.end: "completed",
// "completed_with_failed_solves", "every_solve_failed", "stopped", "lost_robot",
// "could_not_connect", "faulted", "could_not_start".
const char* key(RunVerdict v);
// The outcome in words: "completed", "completed with 3 failed solves (of 100)",
// "failed: every solve failed (100 of 100)", "stopped by the user", "lost the robot: ...",
// "could not connect: ...", with the runner's message after a colon where there is one.
std::string describeOutcome(const RunOutcome& o);
// Whether any metric of the run means something: false when no step ran.
inline bool hasMetrics(const RunOutcome& o) { return o.steps > 0; }
// A run whose result a script must not take for a success (the CLI exits non-zero): every
// solve failed, or no step ran.
bool controlFailed(const RunOutcome& o);

}  // namespace wmr
