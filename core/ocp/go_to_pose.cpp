#include "core/ocp/go_to_pose.hpp"

#include <cmath>

namespace wmr {

Control goToPose(const State& x, const ReferenceSample& r) {
  const double dx = r.x - x(0), dy = r.y - x(1);
  const double rho = std::hypot(dx, dy);
  if (rho < 1e-9) return Control(0.0, 0.5 * std::remainder(r.theta - x(2), 2.0 * M_PI));
  const double bearing = std::atan2(dy, dx);
  double a = std::remainder(bearing - x(2), 2.0 * M_PI);
  double sign = 1.0;
  if (std::abs(a) > M_PI / 2) {  // the goal is behind: reverse toward it
    a = std::remainder(a + M_PI, 2.0 * M_PI);
    sign = -1.0;
  }
  const double b = std::remainder(r.theta - x(2) - a, 2.0 * M_PI);
  const double gamma = 0.5, k = 1.2, h = 1.0;
  const double sinc = std::abs(a) < 1e-6 ? 1.0 : std::sin(a) / a;
  const double v = sign * gamma * std::cos(a) * rho;
  const double w = k * a + gamma * std::cos(a) * sinc * (a + h * b);
  return Control(v, w);
}

}  // namespace wmr
