#include "core/control/manual_controller.hpp"

#include <algorithm>
#include <cmath>

namespace wmr {

namespace {
double finiteOrZero(double x) { return std::isfinite(x) ? x : 0.0; }
double moveTowards(double from, double to, double most) {
  return from + std::clamp(to - from, -most, most);
}
}  // namespace

void ManualCommand::setTarget(const Control& u) {
  const std::lock_guard lock(mutex_);
  // clamp() turns a NaN or an infinity into 0 (stop), as for any controller's output.
  target_ = bounds_.clamp(u);
}

void ManualCommand::nudge(double dv, double domega) {
  const std::lock_guard lock(mutex_);
  target_ = bounds_.clamp(Control(target_(0) + finiteOrZero(dv), target_(1) + finiteOrZero(domega)));
}

void ManualCommand::release(bool v, bool omega) {
  const std::lock_guard lock(mutex_);
  if (v) target_(0) = 0.0;
  if (omega) target_(1) = 0.0;
  target_ = bounds_.clamp(target_);  // bounds that exclude 0 keep the target inside them
}

Control ManualCommand::target() const {
  const std::lock_guard lock(mutex_);
  return target_;
}

ManualController::ManualController(std::shared_ptr<ManualCommand> command, double dt, double vRate,
                                   double omegaRate)
    : command_(std::move(command)) {
  const auto perStep = [dt](double rate) {
    const double d = finiteOrZero(rate) * finiteOrZero(dt);
    return d > 0.0 ? d : 0.0;
  };
  dv_ = perStep(vRate);
  domega_ = perStep(omegaRate);
}

StepResult ManualController::solve(const State&, double, const Reference&) {
  const Control target = command_->target();
  u_ = command_->bounds().clamp(
      Control(moveTowards(u_(0), target(0), dv_), moveTowards(u_(1), target(1), domega_)));
  StepResult r;
  r.u = u_;
  r.status = SolveStatus::Solved;
  r.message = "driven by hand";
  return r;
}

void ManualController::reset() { u_ = Control::Zero(); }

}  // namespace wmr
