#pragma once
// The paper's robot model, once: unicycle kinematics (1), error state (3), error dynamics (4)
// and the linearised error model (5). The functions the NMPC differentiates are templates on
// the scalar (double, or ad::Dual for exact derivatives), so the simulator, the optimal
// control problem, the warm start and the tests all run this one model.
#include <Eigen/Core>
#include <cmath>

#include "core/model/sin_cos.hpp"
#include "core/model/types.hpp"

namespace wmr {

namespace unicycle {

// Where the model's functions take their cos and sin. The library's (the default) are the
// reference: the Ipopt path and the simulator use them, and ad::Dual carries derivatives
// through them. The structured solver evaluates the model with the kernel of
// core/model/sin_cos.hpp, which agrees with them to 2 ulp at less than half their cost.
struct LibraryTrig {
  template <class T>
  static void cosSin(const T& a, T& c, T& s) {
    using std::cos;
    using std::sin;
    c = cos(a), s = sin(a);
  }
};
struct KernelTrig {
  static void cosSin(double a, double& c, double& s) {
    const SinCos r = sinCos(a);
    c = r.c, s = r.s;
  }
};

// The change of pose over one interval: the right-hand side of (1) does not depend on
// (x, y), so a step from any pose is an increment that depends on (theta, v, omega) only.
template <class T>
struct Increment {
  T dx, dy, dtheta;
};

// (1) integrated by RK4 over h in `substeps` parts with constant (v, omega), from heading
// th0. theta' = omega is integrated exactly by every RK4 stage, so RK4 reduces to Simpson's
// rule on the exact heading. This is the discrete model of the optimal control problem.
template <class T, class Trig = LibraryTrig>
Increment<T> rk4(const T& th0, const T& v, const T& w, double h, int substeps) {
  const double hs = h / substeps;
  T th = th0;
  Increment<T> d{T(0.0), T(0.0), T(0.0)};
  T c0, s0, cm, sm, c1, s1;
  Trig::cosSin(th, c0, s0);
  for (int i = 0; i < substeps; ++i) {
    const T thMid = th + (0.5 * hs) * w;
    const T thEnd = th + hs * w;
    Trig::cosSin(thMid, cm, sm);
    Trig::cosSin(thEnd, c1, s1);
    d.dx = d.dx + (hs / 6.0) * (v * (c0 + 4.0 * cm + c1));
    d.dy = d.dy + (hs / 6.0) * (v * (s0 + 4.0 * sm + s1));
    th = thEnd;
    c0 = c1;
    s0 = s1;
  }
  d.dtheta = h * w;
  return d;
}

// The exact flow of (1) for constant (v, omega) over h: an arc of a circle, or a straight
// line when omega vanishes. The embedded simulator's plant.
inline Increment<double> exact(double th, double v, double w, double h) {
  if (std::abs(w) < 1e-9) return {v * h * std::cos(th), v * h * std::sin(th), w * h};
  const double th1 = th + w * h;
  return {v / w * (std::sin(th1) - std::sin(th)), -v / w * (std::cos(th1) - std::cos(th)), w * h};
}

// The error state (3), the reference pose seen from the robot's frame, without wrapping
// theta_e: the NMPC unwraps the reference heading to the robot's so theta_e stays smooth.
template <class T>
struct Error {
  T xe, ye, the;
};
template <class T, class Trig = LibraryTrig>
Error<T> error(const T& x, const T& y, const T& th, double xr, double yr, double thr) {
  T c, s;
  Trig::cosSin(th, c, s);
  const T dx = xr - x, dy = yr - y;
  return {c * dx + s * dy, c * dy - s * dx, thr - th};
}

}  // namespace unicycle

// (1): x' = v cos(theta), y' = v sin(theta), theta' = omega.
State unicycleRhs(const State& x, const Control& u);

// (3): the reference pose seen from the robot frame. theta_e is wrapped to (-pi, pi].
ErrorState errorState(const State& x, const State& xr);

// (3) without wrapping theta_e, for callers that keep headings continuous themselves.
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

// x_{k+1} = F(x_k, u_k): unicycle::rk4 applied to a pose (the NMPC's discrete model).
State integrateUnicycle(const State& x, const Control& u, double h, int substeps = 1);

// unicycle::exact applied to a pose (the simulator's plant).
State exactUnicycle(const State& x, const Control& u, double h);

}  // namespace wmr
