#include "widgets/map/robot_shape.hpp"

#include <cmath>

namespace wmr::widgets {

namespace {
Outline place(const double (*pts)[2], int n, double x, double y, double theta, double scale) {
  Outline o;
  const double c = std::cos(theta), s = std::sin(theta);
  for (int i = 0; i <= n; ++i) {
    const double* p = pts[i % n];
    o.x.push_back(x + scale * (c * p[0] - s * p[1]));
    o.y.push_back(y + scale * (s * p[0] + c * p[1]));
  }
  return o;
}
}  // namespace

Outline robotOutline(double x, double y, double theta, double scale) {
  // 0.5 m long, 0.4 m wide, with a pointed nose so the heading reads at a glance.
  static const double pts[][2] = {{0.25, 0.0}, {0.12, 0.2}, {-0.25, 0.2}, {-0.25, -0.2}, {0.12, -0.2}};
  return place(pts, 5, x, y, theta, scale);
}

Outline poseArrow(double x, double y, double theta, double length) {
  const double pts[][2] = {{0.0, 0.0}, {length, 0.0}, {0.75 * length, 0.12 * length},
                           {length, 0.0}, {0.75 * length, -0.12 * length}, {length, 0.0}};
  Outline o = place(pts, 6, x, y, theta, 1.0);
  o.x.removeLast();
  o.y.removeLast();
  return o;
}

}  // namespace wmr::widgets
