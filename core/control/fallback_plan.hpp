#pragma once
// What every controller does when a solve fails, and how every optimizing controller samples
// its reference: one definition, so that two solvers of the same problem behave alike where
// the solver is not the point.
#include <vector>

#include "core/control/step_result.hpp"
#include "core/problem/input_bounds.hpp"
#include "core/reference/reference.hpp"

namespace wmr {

// The controls of the last good plan still ahead: a failed step applies the next one of
// them (inside (21)), and a stop once the plan is used up.
class FallbackPlan {
 public:
  void remember(const std::vector<Control>& plan) {
    ahead_ = plan;
    index_ = 0;
  }
  void clear() {
    ahead_.clear();
    index_ = 0;
  }
  // Sets r.u and r.fallback for a failed step; time moves on, so the plan advances. The
  // failed solve's last iterate, its cost and its terminal state are dropped: they are no
  // plan, and a view or a log that kept them would show an infeasible horizon as a result.
  void apply(const InputBounds& bounds, StepResult& r) {
    r.predictedStates.clear();
    r.predictedControls.clear();
    r.predictedErrors.clear();
    r.cost.reset();
    r.terminalRegion.reset();
    ++index_;
    if (index_ < ahead_.size()) {
      r.u = bounds.clamp(ahead_[index_]);
      r.fallback = StepResult::Fallback::PreviousPlan;
    } else {
      r.u = Control::Zero();
      r.fallback = StepResult::Fallback::Stop;
    }
  }

 private:
  std::vector<Control> ahead_;
  std::size_t index_ = 0;
};

// The reference at t + k dt, k = 0 .. refs.size() - 1, its heading unwrapped to the robot's
// heading x(2) so that theta_e of (3) is smooth along the plan (the reference itself is
// continuous in t). Writes into refs without allocating.
void sampleHorizon(const Reference& ref, double t, double dt, const State& x,
                   std::vector<ReferenceSample>& refs);

}  // namespace wmr
