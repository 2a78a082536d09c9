#pragma once
// The outline of a skid-steered robot in the world frame, pointed along its heading, for
// drawing a pose (1) as an oriented shape rather than a dot.
#include <QVector>

namespace wmr::widgets {

struct Outline {
  QVector<double> x, y;
};

// A closed outline (first point repeated) about the size of a Pioneer 3-AT, nose at +x.
Outline robotOutline(double x, double y, double theta, double scale = 1.0);
// An arrow from (x, y) along theta, for goal poses.
Outline poseArrow(double x, double y, double theta, double length);

}  // namespace wmr::widgets
