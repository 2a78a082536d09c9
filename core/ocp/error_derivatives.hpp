#pragma once
// The error state (3) at a state with its first and second derivatives over (x, y, theta), in
// closed form: the terminal ingredients whose rows and cost are functions of the terminal
// error state differentiate through it once per Newton step, where nested dual numbers took
// several percent of a structured solve (docs/performance.md). With c = cos(theta),
// s = sin(theta) and (dx, dy) the reference's position less the robot's:
//   x_e = c dx + s dy:    grad (-c, -s,  y_e),  d2: (x,th) s,  (y,th) -c, (th,th) -x_e
//   y_e = c dy - s dx:    grad ( s, -c, -x_e),  d2: (x,th) c,  (y,th)  s, (th,th) -y_e
//   theta_e = theta_r - theta:  grad (0, 0, -1), no curvature.
#include <cmath>

#include "core/model/types.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

struct ErrorDerivatives {
  double e[3];        // x_e, y_e, theta_e
  double J[3][3];     // J[i][j] = d e_i / d (x, y, theta)_j
  double H[2][3][3];  // the Hessians of x_e and y_e
};

inline ErrorDerivatives errorDerivatives(const State& x, const ReferenceSample& r) {
  const double c = std::cos(x(2)), s = std::sin(x(2));
  const double dx = r.x - x(0), dy = r.y - x(1);
  const double xe = c * dx + s * dy, ye = c * dy - s * dx;
  return {{xe, ye, r.theta - x(2)},
          {{-c, -s, ye}, {s, -c, -xe}, {0.0, 0.0, -1.0}},
          {{{0.0, 0.0, s}, {0.0, 0.0, -c}, {s, -c, -xe}},
           {{0.0, 0.0, c}, {0.0, 0.0, s}, {c, s, -ye}}}};
}

}  // namespace wmr
