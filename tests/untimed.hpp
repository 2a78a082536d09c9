#pragma once
// Tests of mathematics must not depend on the speed of the machine (a sanitizer build, a
// loaded CI host): their solves run without a wall-clock limit, which is the default of a run
// that keeps no real-time schedule (SolverSettings::wallClockLimit). Only the tests about the
// deadline set one, and they miss it on purpose.
#include "core/experiment/runner.hpp"
#include "core/settings/solver_settings.hpp"
#include "core/scenario/limits.hpp"

namespace wmr::testing {

inline SolverSettings untimed(SolverSettings o = {}) {
  o.timeLimit = 0.0;
  o.realTime = false;
  return o;
}

inline RunOptions untimedRun(RunOptions o = {}) {
  o.solver = untimed(o.solver);
  return o;
}

}  // namespace wmr::testing
