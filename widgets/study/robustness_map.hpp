#pragma once
// The map of a robustness study (core/experiment/study/robustness.hpp): its start positions
// around the goal, one panel per design, solver and horizon compared, each start coloured by
// how its loop ended: at the goal, away from it (final error past the study's `away`), with
// failed steps, or with every solve failed. Drawn off screen for `robustness --png`.
#include <QString>
#include <optional>
#include <vector>

#include "core/experiment/study/robustness.hpp"

namespace wmr::widgets {

// Saves the map as a PNG of `width` x `height` pixels; false when it cannot be written.
bool saveRobustnessMap(const study::RobustnessConfig& c, const std::vector<Pose>& starts,
                       const std::vector<std::optional<study::RobustnessLoop>>& loops, const QString& path,
                       int width, int height);

}  // namespace wmr::widgets
