#include "core/riccati/cold_start.hpp"

#include "core/ocp/go_to_pose.hpp"

#include <algorithm>
#include <cmath>

namespace wmr::riccati {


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
