#pragma once
// Which lane of the last run a metric is read from, whether that run is of the current
// settings, and how a sentence names the metric: shared by the conditions and the answers.
#include <optional>
#include <string>

#include "core/lesson/state.hpp"

namespace wmr::study {
struct MetricInfo;
}  // namespace wmr::study

namespace wmr::lesson {

// A student reads what was measured, not the metric's id: its label without its definition
// and the unit that the number carries anyway ("final |e|" for e_mm, "final x_e" for xe_mm).
std::string sentenceName(const study::MetricInfo& m);

// The last run finished with the current settings.
bool ranCurrent(const LessonState& s);
// The lane of `design` (or the only lane); nullptr with `why` when the run has no such lane.
// Throws LessonError when no design is named and the run has two lanes (the lesson must say which).
const LaneResult* laneFor(const LessonState& s, std::optional<TerminalDesign> design, std::string& why);

}  // namespace wmr::lesson
