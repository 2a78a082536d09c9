#pragma once
// Membership of a terminal error state in the terminal region (18), and the tolerance with
// which every part of the program judges it. Part of the design, not of a stability check:
// each controller step reports it (core/control/step_result.hpp), the conditions' views
// explain it (core/stability), and a log re-reads it.
#include "core/model/types.hpp"

namespace wmr {

// The tolerance of (18)'s rows, as the solvers meet them: a value within it of zero is zero
// for every decision about the region (membership, and which half y_eT theta_eT < 0 asks
// for), so that the sign of rounding noise decides nothing the user reads.
inline constexpr double kRegionTolerance = 1e-6;

// The sign of theta_eT as (18) reads it: -1, +1, or 0 within kRegionTolerance (then only
// the closed form y_eT theta_eT <= 0 holds, whatever y_eT is).
int regionThetaSign(double thetaE, double tol = kRegionTolerance);

// Membership of a terminal error state in region (18): |x_eT| >= |y_eT| and
// y_eT theta_eT < 0. The optimizer can only impose the closed form y theta <= 0.
struct RegionMembership {
  double xDominance = 0.0;  // |x_eT| - |y_eT|, >= 0 required
  double signProduct = 0.0;  // y_eT * theta_eT, < 0 required (strict)
  bool xDominates = false;
  bool signStrict = false;   // y theta < 0, the paper's strict condition
  bool signClosed = false;   // y theta <= tol, what the optimizer imposes
  bool insideStrict() const { return xDominates && signStrict; }
  bool insideClosed() const { return xDominates && signClosed; }
};

RegionMembership terminalRegionMembership(const ErrorState& xeT, double tol = kRegionTolerance);

}  // namespace wmr
