#pragma once
// The sentence the status bar says about the scenario on the panels: the preset's or the
// file's own description while the task is still theirs, else one made from what is there,
// so that a dragged goal or an edited start never reads as the preset it came from.
#include <QString>

#include "core/scenario/scenario.hpp"

namespace wmr::gui {

// True when `s` poses the task of `base`: the same reference (kind, goal, path) and start.
bool sameTask(const Scenario& s, const Scenario& base);

QString scenarioSummary(const Scenario& s, const Scenario& base);

}  // namespace wmr::gui
