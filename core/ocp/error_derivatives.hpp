#pragma once
// The error state (3) at a state with its first and second derivatives over (x, y, theta), in
// closed form, written once: the stage cost (13) (stage_cost.hpp, both solvers) and the
// terminal ingredients whose rows and cost are functions of the terminal error state
// (terminal_region_pieces.cpp) differentiate through it, where nested dual numbers took
// several percent of a structured solve (docs/performance.md). With c = cos(theta),
// s = sin(theta) and (dx, dy) the reference's position less the robot's:
//   x_e = c dx + s dy:    grad (-c, -s,  y_e),  d2: (x,th) s,  (y,th) -c, (th,th) -x_e
//   y_e = c dy - s dx:    grad ( s, -c, -x_e),  d2: (x,th) c,  (y,th)  s, (th,th) -y_e
//   theta_e = theta_r - theta:  grad (0, 0, -1), no curvature.
// Only the heading's row and column of the Hessians are not zero. Trig: the library's sine
// and cosine (the Ipopt path) or the model's kernel (the structured solver).
#include <cmath>

#include "core/model/types.hpp"
#include "core/model/unicycle.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

struct ErrorDerivatives {
  double e[3];        // x_e, y_e, theta_e
  double J[3][3];     // J[i][j] = d e_i / d (x, y, theta)_j
  double H[2][3][3];  // the Hessians of x_e and y_e
};

template <class Trig = unicycle::LibraryTrig>
ErrorDerivatives errorDerivatives(double x, double y, double th, const ReferenceSample& r) {
  double c, s;
  Trig::cosSin(th, c, s);
  const double dx = r.x - x, dy = r.y - y;
  const double xe = c * dx + s * dy, ye = c * dy - s * dx;
  return {{xe, ye, r.theta - th},
          {{-c, -s, ye}, {s, -c, -xe}, {0.0, 0.0, -1.0}},
          {{{0.0, 0.0, s}, {0.0, 0.0, -c}, {s, -c, -xe}},
           {{0.0, 0.0, c}, {0.0, 0.0, s}, {c, s, -ye}}}};
}

inline ErrorDerivatives errorDerivatives(const State& x, const ReferenceSample& r) {
  return errorDerivatives(x(0), x(1), x(2), r);
}

}  // namespace wmr
