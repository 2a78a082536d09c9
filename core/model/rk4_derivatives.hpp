#pragma once
// The RK4 increment of the discrete model (unicycle::rk4) with its exact first and second
// derivatives over (theta, v, omega), in closed form. Every solve of the NMPC evaluates
// them at each stage of each iteration; as nested dual numbers they cost several sincos
// per node and level and were most of a structured solve's time (docs/performance.md).
//
// With Simpson's rule on the exact heading, the increment is a weighted sum over the nodes
// phi_n = theta + a_n omega (a_n = n h / (2 substeps), weights w_n of the composite rule):
//   dx = v sum w_n cos(phi_n),   dy = v sum w_n sin(phi_n),   dtheta = h omega,
// so each derivative is one of the sums C_m = sum w_n a_n^m cos(phi_n), S_m likewise
// (m = 0, 1, 2): one sincos per node in all (docs/theory.md, "The model's derivatives").
#include "core/model/unicycle.hpp"

namespace wmr::unicycle {

struct IncrementDerivatives {
  Increment<double> value;  // bit for bit unicycle::rk4<double, KernelTrig>
  double gx[3], gy[3];      // d dx, d dy over (theta, v, omega); d dtheta = (0, 0, h)
  double hx[3][3], hy[3][3];  // their second derivatives (symmetric)
};

IncrementDerivatives rk4Derivatives(double theta, double v, double omega, double h, int substeps);

}  // namespace wmr::unicycle
