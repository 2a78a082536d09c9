#pragma once
#include <cmath>
#include <numbers>

namespace wmr {

// Wraps an angle to (-pi, pi]; the error state (3) uses this interval.
inline double wrapAngle(double a) {
  constexpr double pi = std::numbers::pi;
  constexpr double twoPi = 2.0 * std::numbers::pi;
  double r = std::fmod(a + pi, twoPi);
  if (r <= 0.0) r += twoPi;  // fmod keeps the sign of a + pi
  return r - pi;
}

// The angle equal to `a` modulo 2 pi that lies closest to `near`. Keeps a heading
// continuous over a horizon or along a trajectory.
inline double unwrapNear(double a, double near) { return near + wrapAngle(a - near); }

inline double degToRad(double d) { return d * std::numbers::pi / 180.0; }
inline double radToDeg(double r) { return r * 180.0 / std::numbers::pi; }

}  // namespace wmr
