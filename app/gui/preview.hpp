#pragma once
// What the map shows of a scenario before it runs: the goal of point stabilization, or the
// reference path (2) sampled over the run's duration.
#include <QVector>
#include <optional>

#include "core/scenario/scenario.hpp"

namespace wmr::gui {

struct ScenarioPreview {
  std::optional<Pose> goal;
  QVector<double> pathX, pathY;
};

ScenarioPreview previewOf(const Scenario& s);

}  // namespace wmr::gui
