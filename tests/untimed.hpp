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

// A run of `s` solved by `o` without a wall-clock limit, on the ideal simulator.
inline RunSettings untimedRun(Scenario s, SolverSettings o = {}) {
  return RunSettings{.scenario = std::move(s), .solver = untimed(std::move(o))};
}

}  // namespace wmr::testing
