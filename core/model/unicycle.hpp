#pragma once
// The paper's robot model: unicycle kinematics (1), error state (3), error dynamics (4)
// and the linearised error model (5).
#include <Eigen/Core>

#include "core/model/types.hpp"

namespace wmr {

// (1): x' = v cos(theta), y' = v sin(theta), theta' = omega.
State unicycle(const State& x, const Control& u);

// (3): the reference pose seen from the robot frame. theta_e is wrapped to (-pi, pi].
ErrorState errorState(const State& x, const State& xr);

// (3) without wrapping theta_e, for callers that keep headings continuous themselves
// (the NMPC horizon unwraps the reference to the robot's heading).
ErrorState errorStateUnwrapped(const State& x, const State& xr);

// (4): the time derivative of the error state, given the robot's control u and the
// reference control u_r = (v_r, omega_r).
ErrorState errorDynamics(const ErrorState& xe, const Control& u, const Control& ur);

// u_e = (-v + v_r cos(theta_e), omega_r - omega), the input of (5) and of the cost (7).
ErrorControl errorControl(const ErrorState& xe, const Control& u, const Control& ur);

// (5): x_e' = A x_e + B u_e, the linearisation of (4) about x_e = 0, u_e = 0.
struct LinearErrorModel {
  Eigen::Matrix3d A;
  Eigen::Matrix<double, 3, 2> B;
};
LinearErrorModel linearErrorModel(const Control& ur);

// One explicit RK4 step of (1) over h, split into `substeps` equal parts. Used by the
// embedded simulator; the NMPC has its own templated copy for automatic differentiation.
State integrateUnicycle(const State& x, const Control& u, double h, int substeps = 1);

// The exact solution of (1) for constant u over h (arc of a circle, or a straight line).
State exactUnicycle(const State& x, const Control& u, double h);

}  // namespace wmr
