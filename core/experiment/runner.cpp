#include "core/experiment/runner.hpp"

#include <chrono>
#include <cmath>
#include <thread>

#include "core/model/unicycle.hpp"
#include "core/experiment/controller_factory.hpp"

namespace wmr {

const char* toString(RunEnd e) {
  switch (e) {
    case RunEnd::Completed: return "completed";
    case RunEnd::Stopped: return "stopped";
    case RunEnd::Faulted: return "faulted";
  }
  return "unknown";
}

ClosedLoopRunner::ClosedLoopRunner(Scenario scenario, Plant& plant, RunOptions options)
    : scenario_(std::move(scenario)), plant_(plant), options_(options) {
  setSpeed(options.speed);
}

void ClosedLoopRunner::pause() {
  std::lock_guard lock(mutex_);
  paused_ = true;
  stepsGranted_ = 0;
}

void ClosedLoopRunner::resume() {
  {
    std::lock_guard lock(mutex_);
    paused_ = false;
  }
  cv_.notify_all();
}

void ClosedLoopRunner::stepOnce() {
  {
    std::lock_guard lock(mutex_);
    paused_ = true;
    ++stepsGranted_;
  }
  cv_.notify_all();
}

void ClosedLoopRunner::stop() {
  stop_ = true;
  cv_.notify_all();
  plant_.stop();  // a robot stops now, not at the end of the current step
}

void ClosedLoopRunner::setSpeed(double speed) {
  speed_ = std::isfinite(speed) && speed > 0.0 ? speed : 1.0;
}

bool ClosedLoopRunner::waitToProceed(bool& waited) {
  std::unique_lock lock(mutex_);
  waited = false;
  if (paused_ && stepsGranted_ == 0) {
    waited = true;
    state_ = RunnerState::Paused;
    cv_.wait(lock, [this] { return stop_ || !paused_ || stepsGranted_ > 0; });
  }
  if (stop_) return false;
  if (paused_ && stepsGranted_ > 0) --stepsGranted_;
  state_ = RunnerState::Running;
  return true;
}

namespace {

// Whatever happens in the loop, the plant ends at a standstill.
struct StopOnExit {
  Plant& plant;
  ~StopOnExit() { plant.stop(); }
};

}  // namespace

RunOutcome ClosedLoopRunner::run() {
  using Clock = std::chrono::steady_clock;
  state_ = RunnerState::Running;
  records_.clear();
  RunOutcome out;
  StopOnExit guard{plant_};

  const std::unique_ptr<Reference> ref = scenario_.reference.make();
  const std::unique_ptr<Controller> controllerOwner =
      makeController(scenario_, options_.solver, options_.substeps);
  Controller& controller = *controllerOwner;
  for (RunObserver* o : observers_) o->onRunStarted(scenario_, plant_.name());

  Measurement meas = plant_.reset(scenario_.start);
  const double dt = scenario_.dt;
  const int steps = scenario_.steps();
  if (!meas.ok) {
    out.end = RunEnd::Faulted;
    out.message = meas.error.empty() ? "the plant failed to start" : meas.error;
  }
  Control lastU = Control::Zero();
  auto wallStart = Clock::now();
  double pacedTime = 0.0;  // simulated seconds covered since wallStart
  for (int k = 0; k < steps && meas.ok; ++k) {
    bool waited = false;
    if (!waitToProceed(waited)) {
      out.end = RunEnd::Stopped;
      out.message = "stopped by the user";
      break;
    }
    if (waited) wallStart = Clock::now(), pacedTime = 0.0;  // a pause is not lateness
    const double t = k * dt;
    StepRecord rec;
    rec.k = k;
    rec.t = t;
    rec.x = meas.x;
    rec.ref = ref->at(t);
    rec.xe = errorState(meas.x, rec.ref.pose());
    rec.solve = controller.solve(meas.x, t, *ref);
    // The NMPC already guarantees (21); the runner checks again because the plant must
    // never see anything else.
    rec.u = scenario_.bounds.clamp(rec.solve.u);
    lastU = rec.u;
    for (RunObserver* o : observers_) o->onStep(rec);
    records_.push_back(std::move(rec));

    if (stop_) {
      out.end = RunEnd::Stopped;
      out.message = "stopped by the user";
      out.steps = k + 1;
      break;
    }
    meas = plant_.step(lastU, dt);
    out.steps = k + 1;
    if (!meas.ok) {
      // A robot's step that stop() cut short fails by design: that is the user's stop.
      out.end = stop_ ? RunEnd::Stopped : RunEnd::Faulted;
      out.message = stop_ ? "stopped by the user"
                          : meas.error.empty() ? "the plant reported a fault" : meas.error;
      break;
    }
    if (options_.paced && !plant_.realTime()) {
      // Pace against a moving origin so that a change of speed or a pause does not make
      // the loop sprint to catch up.
      const double speed = speed_.load();
      pacedTime += dt / speed;
      // Capped before the conversion to nanoseconds, which overflows past 292 years (a
      // speed of 1e-300 would otherwise not pace at all); an hour per step is already
      // more than a user can mean (limits::kSpeed).
      const double wait = std::min(pacedTime, 3600.0 * (k + 1));
      const auto due = wallStart + std::chrono::duration_cast<Clock::duration>(
                                       std::chrono::duration<double>(wait));
      const auto now = Clock::now();
      if (due > now) {
        std::this_thread::sleep_until(due);
      } else if (now - due > std::chrono::milliseconds(200)) {
        wallStart = now;
        pacedTime = 0.0;
      }
    }
  }
  out.finalTime = out.steps * dt;
  out.finalState = meas.x;
  out.finalVelocity = meas.velocity;
  state_ = RunnerState::Finished;
  plant_.stop();
  for (RunObserver* o : observers_) o->onRunFinished(out);
  return out;
}

}  // namespace wmr
