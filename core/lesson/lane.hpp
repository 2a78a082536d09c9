#pragma once
// Which lane of the last run a metric is read from, and whether that run is of the current
// settings: shared by the conditions and the answers.
#include <optional>
#include <string>

#include "core/lesson/state.hpp"

namespace wmr::lesson {

// The last run finished with the current settings.
bool ranCurrent(const LessonState& s);
// The lane of `design` (or the only lane); nullptr with `why` when the run has no such lane.
// Throws LessonError when no design is named and the run has two lanes (the lesson must say which).
const LaneResult* laneFor(const LessonState& s, std::optional<TerminalDesign> design, std::string& why);

}  // namespace wmr::lesson
