#include "core/model/unicycle.hpp"

#include <algorithm>
#include <cmath>

#include "core/model/angle.hpp"

namespace wmr {

State unicycleRhs(const State& x, const Control& u) {
  return State(u(0) * std::cos(x(2)), u(0) * std::sin(x(2)), u(1));
}

ErrorState errorStateUnwrapped(const State& x, const State& xr) {
  const auto e = unicycle::error(x(0), x(1), x(2), xr(0), xr(1), xr(2));
  return ErrorState(e.xe, e.ye, e.the);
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
  const auto d = unicycle::rk4(x(2), u(0), u(1), h, std::max(1, substeps));
  return State(x(0) + d.dx, x(1) + d.dy, x(2) + d.dtheta);
}

State exactUnicycle(const State& x, const Control& u, double h) {
  const auto d = unicycle::exact(x(2), u(0), u(1), h);
  return State(x(0) + d.dx, x(1) + d.dy, x(2) + d.dtheta);
}

}  // namespace wmr
