#pragma once
// Driving by hand: a Controller whose command a person sets (the arrow keys or the on-screen
// buttons of the app's "Drive by hand" mode), run by the same ClosedLoopRunner as every NMPC,
// so that the map and the plots show the error state (3)-(5) of a hand-driven robot live.
// The person moves a target; the controller moves the applied control towards it at a
// bounded rate each step, so a released key slows the robot to a stop instead of jerking it.
// Threads: ManualCommand's members from any thread (the GUI's); solve() on the runner's.
#include <memory>
#include <mutex>
#include <string>

#include "core/control/controller.hpp"
#include "core/problem/input_bounds.hpp"

namespace wmr {

// The target a person sets, shared by the GUI and the controller; always finite and inside
// (21), whatever it was given (a NaN component is 0).
class ManualCommand {
 public:
  explicit ManualCommand(const InputBounds& bounds) : bounds_(bounds) {}
  void setTarget(const Control& u);
  // target += (dv, domega), then clamped into (21).
  void nudge(double dv, double domega);
  // That part of the target back to zero: the robot slows to a stop on it.
  void release(bool v, bool omega);
  Control target() const;
  const InputBounds& bounds() const { return bounds_; }

 private:
  mutable std::mutex mutex_;
  const InputBounds bounds_;
  Control target_ = Control::Zero();
};

class ManualController final : public Controller {
 public:
  // Rates of change of v (m/s^2) and omega (rad/s^2) towards the target; dt is the run's
  // step. Non-finite or negative rates are taken as 0 (the control never moves).
  ManualController(std::shared_ptr<ManualCommand> command, double dt, double vRate = 0.6,
                   double omegaRate = 2.0);

  // The applied control one step closer to the target; no plan (the person is the plan).
  StepResult solve(const State& x, double t, const Reference& ref) override;
  void reset() override;  // applied control back to zero
  std::string describe() const override { return "driven by hand"; }

 private:
  std::shared_ptr<ManualCommand> command_;
  double dv_, domega_;  // the most one step changes v and omega by
  Control u_ = Control::Zero();
};

}  // namespace wmr
