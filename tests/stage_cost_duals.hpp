#pragma once
// The stage cost (7) with the weights (13) on any scalar, straight from its definition:
// x_e' Q x_e + u_e' R u_e with the error state (3) of the model (unicycle::error) and
// u_e = (-v + v_r cos(theta_e), omega_r - omega). On ad::Dual and ad::Dual2 it is the test
// oracle of the closed form that both solvers use (StageCost::evaluate); no solver reads it.
#include "core/model/unicycle.hpp"
#include "core/ocp/stage_cost.hpp"

namespace wmr::test {

template <class T>
T stageCostOf(const StageCost& c, const T& x, const T& y, const T& th, const T& v, const T& om,
              const ReferenceSample& r) {
  const auto e = unicycle::error<T>(x, y, th, r.x, r.y, r.theta);
  T ce, se;
  unicycle::LibraryTrig::cosSin(e.the, ce, se);
  const T u1 = r.v * ce - v;
  const T u2 = r.omega - om;
  return c.w.q11 * (e.xe * e.xe) + c.w.q22 * (e.ye * e.ye) + c.w.q33 * (e.the * e.the) +
         c.w.r11 * (u1 * u1) + c.w.r22 * (u2 * u2);
}

}  // namespace wmr::test
