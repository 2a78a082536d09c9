#include "core/riccati/cold_start.hpp"

#include <algorithm>
#include <cmath>

namespace wmr::riccati {

namespace {

// The go-to-pose feedback (Aicardi et al., 1995) of core/nmpc/warm_start.cpp, the same
// formula so that both solvers start a parking problem from the same plan.
Control goToPose(const State& x, const ReferenceSample& r) {
  const double dx = r.x - x(0), dy = r.y - x(1);
  const double rho = std::hypot(dx, dy);
  if (rho < 1e-9) return Control(0.0, 0.5 * std::remainder(r.theta - x(2), 2.0 * M_PI));
  const double bearing = std::atan2(dy, dx);
  double a = std::remainder(bearing - x(2), 2.0 * M_PI);
  double sign = 1.0;
  if (std::abs(a) > M_PI / 2) {
    a = std::remainder(a + M_PI, 2.0 * M_PI);
    sign = -1.0;
  }
  const double b = std::remainder(r.theta - x(2) - a, 2.0 * M_PI);
  const double gamma = 0.5, k = 1.2, h = 1.0;
  const double sinc = std::abs(a) < 1e-6 ? 1.0 : std::sin(a) / a;
  return Control(sign * gamma * std::cos(a) * rho, k * a + gamma * std::cos(a) * sinc * (a + h * b));
}

}  // namespace

void coldStart(const Ocp& ocp, const State& x0, const std::vector<ReferenceSample>& refs,
               Iterate& it) {
  const int N = static_cast<int>(it.u.size());
  const bool stationary = std::all_of(refs.begin(), refs.begin() + N + 1, [](const ReferenceSample& r) {
    return r.v == 0.0 && r.omega == 0.0;
  });
  it.x[0] = x0;
  for (int k = 0; k < N; ++k) {
    it.u[k] = ocp.bounds.clamp(stationary ? goToPose(it.x[k], refs[k]) : refs[k].control());
    it.x[k + 1] = ocp.model.next(it.x[k], it.u[k]);
  }
  for (Vec3& l : it.lambda) l.setZero();
  for (Vec2& z : it.zl) z.setZero();
  for (Vec2& z : it.zu) z.setZero();
  it.nu.setZero();
  it.s.setZero();
  it.y.setZero();
  it.hasDuals = false;
}

void shiftForWarmStart(const Ocp& ocp, const std::vector<ReferenceSample>& refs, Iterate& it) {
  const int N = static_cast<int>(it.u.size());
  const Control u = ocp.bounds.clamp(0.5 * (refs[N - 1].control() + refs[N].control()));
  shiftIterate(it, u, [&](const Vec3& x, const Vec2& v) { return ocp.model.next(x, v); });
}

}  // namespace wmr::riccati
