#pragma once
// What a lesson's conditions look at: the app's settings now, at the step's start, and the
// last finished run. The app (or a test, or the CLI) keeps it up to date.
#include <optional>
#include <vector>

#include "core/experiment/study/study_metrics.hpp"
#include "core/experiment/study/study_param.hpp"
#include "core/settings/solver_settings.hpp"

namespace wmr::lesson {

struct LaneResult {
  TerminalDesign design;
  study::CellMetrics metrics;
};

struct LessonState {
  study::CellSettings current;                 // the settings now (scenario, solver, simulator effects)
  study::CellSettings atStepStart;             // right after the step's setup was applied
  std::optional<study::CellSettings> lastRunSettings;  // what the last run ran with
  std::vector<LaneResult> lastRun;             // one per lane of the last finished run (empty: none)
  // Added to the shared API: how runs are made, for the `minimal` condition's own runs
  // (the step's setup sets them: applySetup(const Setup&, LessonState&)).
  bool compare = false;                        // equality and region side by side
  // How the last run was made: a run counts for the current settings only when this and
  // lastRunSettings' solver and real-time iteration match too (recordRun sets it).
  bool lastRunCompare = false;
};

// Stores a finished run of the current settings (what the app calls after a run ends, with
// one LaneResult per lane): lastRun, lastRunSettings, lastRunCompare.
void recordRun(LessonState& s, std::vector<LaneResult> lanes);

// Whether two settings are the same for every purpose of a run (scenario and simulator).
bool sameSettings(const study::CellSettings& a, const study::CellSettings& b);

}  // namespace wmr::lesson
