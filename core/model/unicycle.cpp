#include "core/model/unicycle.hpp"

#include <cmath>

#include "core/model/angle.hpp"

namespace wmr {

State unicycle(const State& x, const Control& u) {
  return State(u(0) * std::cos(x(2)), u(0) * std::sin(x(2)), u(1));
}

ErrorState errorStateUnwrapped(const State& x, const State& xr) {
  const double c = std::cos(x(2));
  const double s = std::sin(x(2));
  const double dx = xr(0) - x(0);
  const double dy = xr(1) - x(1);
  return ErrorState(c * dx + s * dy, -s * dx + c * dy, xr(2) - x(2));
}

ErrorState errorState(const State& x, const State& xr) {
  ErrorState e = errorStateUnwrapped(x, xr);
  e(2) = wrapAngle(e(2));
  return e;
}

ErrorState errorDynamics(const ErrorState& xe, const Control& u, const Control& ur) {
  const double v = u(0), w = u(1), vr = ur(0), wr = ur(1);
  return ErrorState(w * xe(1) - v + vr * std::cos(xe(2)),  //
                    -w * xe(0) + vr * std::sin(xe(2)),     //
                    wr - w);
}

ErrorControl errorControl(const ErrorState& xe, const Control& u, const Control& ur) {
  return ErrorControl(-u(0) + ur(0) * std::cos(xe(2)), ur(1) - u(1));
}

LinearErrorModel linearErrorModel(const Control& ur) {
  LinearErrorModel m;
  m.A << 0.0, ur(1), 0.0,  //
      -ur(1), 0.0, ur(0),  //
      0.0, 0.0, 0.0;
  m.B << 1.0, 0.0,  //
      0.0, 0.0,     //
      0.0, 1.0;
  return m;
}

State integrateUnicycle(const State& x, const Control& u, double h, int substeps) {
  if (substeps < 1) substeps = 1;
  const double hs = h / substeps;
  State s = x;
  for (int i = 0; i < substeps; ++i) {
    const State k1 = unicycle(s, u);
    const State k2 = unicycle(s + 0.5 * hs * k1, u);
    const State k3 = unicycle(s + 0.5 * hs * k2, u);
    const State k4 = unicycle(s + hs * k3, u);
    s += hs / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

State exactUnicycle(const State& x, const Control& u, double h) {
  const double v = u(0), w = u(1), th = x(2);
  if (std::abs(w) < 1e-9) {
    return State(x(0) + v * h * std::cos(th), x(1) + v * h * std::sin(th), th + w * h);
  }
  const double th1 = th + w * h;
  return State(x(0) + v / w * (std::sin(th1) - std::sin(th)),
               x(1) - v / w * (std::cos(th1) - std::cos(th)), th1);
}

}  // namespace wmr
