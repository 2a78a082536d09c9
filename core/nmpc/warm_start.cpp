#include "core/nmpc/warm_start.hpp"

#include "core/ocp/go_to_pose.hpp"

#include <algorithm>
#include <cmath>

namespace wmr::nmpc {


PrimalDual coldStart(const Ocp& ocp, const State& x0, const std::vector<ReferenceSample>& refs) {
  const Layout L = ocp.layout();
  const bool stationary = std::all_of(refs.begin(), refs.end(), [](const ReferenceSample& r) {
    return r.v == 0.0 && r.omega == 0.0;
  });
  PrimalDual p;
  p.z.assign(L.variables(), 0.0);
  State x = x0;
  for (int k = 0; k < L.N; ++k) {
    const Control u = ocp.bounds.clamp(stationary ? goToPose(x, refs[k])
                                                  : Control(refs[k].v, refs[k].omega));
    p.z[L.u(k)] = u(0), p.z[L.u(k) + 1] = u(1);
    x = ocp.model.next(x, u);
    for (int i = 0; i < 3; ++i) p.z[L.x(k + 1) + i] = x(i);
  }
  return p;
}

PrimalDual shifted(const Ocp& ocp, const PrimalDual& prev,
                   const std::vector<ReferenceSample>& refs) {
  const Layout L = ocp.layout();
  const int n = L.variables();
  PrimalDual p = prev;
  // Primal and bound multipliers: one stage block (u_k, x_{k+1}) to the left.
  const auto shiftLeft = [n](std::vector<double>& v) {
    std::copy(v.begin() + Layout::stage, v.begin() + n, v.begin());
  };
  shiftLeft(p.z);
  if (p.hasDuals) {
    shiftLeft(p.zL);
    shiftLeft(p.zU);
    // Constraint multipliers: continuity rows by 3; terminal rows keep their place.
    std::copy(p.lambda.begin() + L.continuityRow(1), p.lambda.begin() + L.terminalRow(0),
              p.lambda.begin());
  }
  const int last = L.N - 1;
  // The old plan's terminal state, where the appended interval starts. Read from the plan
  // before the shift: for N = 1 the shifted x_{N-1} is x_0, which is not in z at all.
  const int xOld = L.x(L.N);
  const State xT(prev.z[xOld], prev.z[xOld + 1], prev.z[xOld + 2]);
  const ReferenceSample& r0 = refs[L.N - 1];
  const ReferenceSample& r1 = refs[L.N];
  // The reference control over the appended interval, not the terminal controller (15):
  // (15) is the candidate of the stability proof, but at rest on the edge of region (18) it
  // drives the robot, and the region design then needed 1.5-2.8 times the iterations. The
  // mean of u_r at both ends follows a curving reference more closely than u_r at the start
  // (the terminal equality starts less violated; docs/performance.md).
  Control u(0.5 * (r0.v + r1.v), 0.5 * (r0.omega + r1.omega));
  u = ocp.bounds.clamp(u);
  p.z[L.u(last)] = u(0), p.z[L.u(last) + 1] = u(1);
  const State xN = ocp.model.next(xT, u);
  for (int i = 0; i < 3; ++i) p.z[L.x(L.N) + i] = xN(i);
  return p;
}

}  // namespace wmr::nmpc
