#pragma once
// What a closed loop asks of a controller: given the measured state at time t and the
// reference, the control to apply now, with the plan behind it. The NMPC on Ipopt is one
// implementation (core/nmpc/nmpc_controller.hpp); a runner, a benchmark or a test drives any
// implementation the same way.
#include <string>

#include "core/control/step_result.hpp"
#include "core/model/types.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

class Controller {
 public:
  virtual ~Controller() = default;

  // The control for measured state x at time t (finite and inside the bounds (21), whatever
  // happened inside) with its plan and statistics. Failure is data: StepResult::status and
  // its fallback, never an exception.
  virtual StepResult solve(const State& x, double t, const Reference& ref) = 0;

  // Forgets every memory of earlier steps (the warm start, the fallback plan).
  virtual void reset() = 0;

  // What runs, in words, for logs and exported files ("NMPC, terminal region (18), Ipopt/ldl").
  virtual std::string describe() const = 0;
};

}  // namespace wmr
