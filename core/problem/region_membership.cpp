#include "core/problem/region_membership.hpp"

#include <cmath>

namespace wmr {

int regionThetaSign(double thetaE, double tol) {
  if (!(std::abs(thetaE) > tol)) return 0;
  return thetaE > 0.0 ? 1 : -1;
}

RegionMembership terminalRegionMembership(const ErrorState& xeT, double tol) {
  RegionMembership m;
  m.xDominance = std::abs(xeT(0)) - std::abs(xeT(1));
  m.signProduct = xeT(1) * xeT(2);
  // Judged in the squared form x_eT^2 - y_eT^2 >= 0 that the NMPC imposes: near the origin
  // |x| - |y| magnifies a constraint met to the solver's tolerance.
  m.xDominates = xeT(0) * xeT(0) - xeT(1) * xeT(1) >= -tol;
  m.signStrict = m.signProduct < 0.0;
  m.signClosed = m.signProduct <= tol;
  return m;
}

}  // namespace wmr
