#pragma once
// The discrete model of the optimal control problem: the unicycle (1) of core/model, one
// RK4 step of dt in `substeps` parts per shooting interval.
#include "core/model/unicycle.hpp"

namespace wmr {

struct DiscreteModel {
  double dt = 0.3;
  int substeps = 1;

  template <class T, class Trig = unicycle::LibraryTrig>
  unicycle::Increment<T> increment(const T& theta, const T& v, const T& omega) const {
    return unicycle::rk4<T, Trig>(theta, v, omega, dt, substeps);
  }
  State next(const State& x, const Control& u) const {
    return integrateUnicycle(x, u, dt, substeps);
  }
};

}  // namespace wmr
