#pragma once
// The primal-dual iterate of the interior point method, stage by stage: what a solve starts
// from (a cold roll-out or the shifted previous plan) and what it leaves (the plan). Sized
// from the dims at construction.
#include <vector>

#include "core/riccati/lq_solver.hpp"

namespace wmr::riccati {

struct Iterate {
  std::vector<Vec2> u;       // u_0 .. u_{N-1}
  std::vector<Vec3> x;       // x_0 (the measurement) .. x_N
  std::vector<Vec3> lambda;  // multipliers of the continuity rows x_{k+1} - F(x_k, u_k)
  std::vector<Vec2> zl, zu;  // multipliers of the bounds (21) on u_k, lower and upper
  TermVec nu;                // multipliers of the terminal equality rows
  TermVec s, y;              // slacks of the terminal inequality sides and their multipliers
  bool hasDuals = false;     // a warm start carries its multipliers

  explicit Iterate(const RiccatiDims& d)
      : u(d.N, Vec2::Zero()), x(d.N + 1, Vec3::Zero()), lambda(d.N, Vec3::Zero()),
        zl(d.N, Vec2::Zero()), zu(d.N, Vec2::Zero()), nu(d.ne), s(d.ni), y(d.ni) {
    nu.setZero();
    s.setZero();
    y.setZero();
  }
};

// Drops the first interval and appends one driven by `uLast` (from the old terminal state
// through `next`), multipliers of the appended interval repeating the last interval's; the
// terminal multipliers and slacks keep their place. Allocation-free.
template <class Next>
void shiftIterate(Iterate& it, const Vec2& uLast, Next&& next) {
  const int N = static_cast<int>(it.u.size());
  const Vec3 xT = it.x[N];
  for (int k = 0; k + 1 < N; ++k) {
    it.u[k] = it.u[k + 1];
    it.zl[k] = it.zl[k + 1];
    it.zu[k] = it.zu[k + 1];
    it.lambda[k] = it.lambda[k + 1];
  }
  for (int k = 1; k < N; ++k) it.x[k] = it.x[k + 1];
  it.u[N - 1] = uLast;
  it.x[N] = next(xT, uLast);
}

}  // namespace wmr::riccati
