#pragma once
// A long run's records made up for the benchmarks of reading logs (bench-logs, bench-gui):
// full-precision numbers in every cell, none of them constant, plans of `plan` states.
#include <cmath>
#include <vector>

#include "core/experiment/step_record.hpp"

namespace wmr::testing {

inline std::vector<StepRecord> syntheticRun(int rows, int plan) {
  std::vector<StepRecord> out(static_cast<std::size_t>(rows));
  for (int k = 0; k < rows; ++k) {
    StepRecord& r = out[std::size_t(k)];
    const double t = 0.3 * k, s = std::sin(1e-3 * k), c = std::cos(1e-3 * k);
    r.k = k;
    r.t = t;
    r.x = State(2.0 * s, 2.0 - 2.0 * c, 1e-3 * k);
    r.ref.x = 2.0;
    r.ref.y = 2.0;
    r.ref.theta = 1.5707963267948966;
    r.xe = ErrorState(0.1 * s, -0.1 * c, 0.01 * s * c);
    r.u = Control(0.6 * c, -0.7 * s);
    r.solve.status = SolveStatus::Solved;  // a solved step has its cost and (18) flag
    r.solve.cost = 1.0 / (1.0 + k);
    r.solve.terminalRegion = RegionMembership{};
    r.solve.iterations = 5 + k % 7;
    r.solve.solveMs = 0.5 + 0.25 * s * s;
    r.solve.constraintViolation = 1e-9 * c * c;
    for (int j = 0; plan > 0 && j <= plan; ++j)
      r.solve.predictedStates.push_back(State(s + 1e-2 * j, c - 1e-2 * j, 1e-3 * (k + j)));
    r.solve.predictedErrors.push_back(ErrorState(1e-3 * s, 1e-3 * c, 0.0));
  }
  return out;
}


}  // namespace wmr::testing
