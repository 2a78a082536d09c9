// What other threads ask of a run while runAll() runs it: pause, resume, one step, stop, an
// interrupt, a new speed, and a paused run's new controller (docs/user-guide.md, "Editing
// while paused"). Each takes the runner's lock and wakes the loop; none waits for a step.
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/runner.hpp"

namespace wmr {

namespace {
constexpr const char* kStoppedByUser = "stopped by the user";
}  // namespace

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

void ClosedLoopRunner::stop() { stop(RunEnd::Stopped, kStoppedByUser); }

void ClosedLoopRunner::interrupt(std::string why) { stop(RunEnd::Interrupted, std::move(why)); }

void ClosedLoopRunner::stop(RunEnd end, std::string why) {
  {
    // Under the lock: a waiter between its check and its wait would miss the notification.
    std::lock_guard lock(mutex_);
    if (!stop_) {  // the first reason stands
      stopEnd_ = end;
      stopMessage_ = std::move(why);
    }
    stop_ = true;
  }
  cv_.notify_all();
  // A robot stops now, not at the end of the current step. lanes_ never changes after
  // construction, so reading it from this thread is safe.
  for (RunLane& l : lanes_) l.plant->stop();
}

void ClosedLoopRunner::setSpeed(double speed) {
  {
    std::lock_guard lock(mutex_);
    speed_ = std::isfinite(speed) && speed > 0.0 ? speed : 1.0;
    ++speedChanges_;
  }
  cv_.notify_all();  // a step waiting out a slow speed takes the new one at once
}

namespace {
bool samePose(const Pose& a, const Pose& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

// What a controller change may not touch: the plant, the reference and the log's time grid
// were made from them when the run started.
std::string fixedDuringRun(const Scenario& run, const Scenario& s) {
  if (s.dt != run.dt) return "dt (every row of the run is at t = k dt, and Table I integrates over dt)";
  if (s.duration != run.duration) return "the duration";
  if (s.bounds.v_min != run.bounds.v_min || s.bounds.v_max != run.bounds.v_max ||
      s.bounds.omega_min != run.bounds.omega_min || s.bounds.omega_max != run.bounds.omega_max)
    return "the input bounds (21) (the plant was made with them)";
  if (!samePose(s.start, run.start)) return "the start pose";
  if (s.reference.kind != run.reference.kind || !samePose(s.reference.goal, run.reference.goal))
    return "the reference";
  return {};
}
}  // namespace

void ClosedLoopRunner::changeController(int lane, const Scenario& settings, const SolverSettings& solver) {
  if (lane < 0 || lane >= laneCount()) throw std::invalid_argument("no lane " + std::to_string(lane));
  // lanes_[lane].settings.scenario changes only on the runner's thread, at a step's start under the
  // lock, when the change below takes effect.
  auto p = std::make_unique<PendingChange>();
  {
    std::lock_guard lock(mutex_);
    if (const std::string what = fixedDuringRun(lanes_[lane].settings.scenario, settings); !what.empty())
      throw std::invalid_argument(what + " cannot change during a run; stop it and run again");
    p->change.scenario = lanes_[lane].settings.scenario;
  }
  Scenario& s = p->change.scenario;
  s.design = settings.design;
  s.N = settings.N;
  s.weights = settings.weights;
  s.gains = settings.gains;
  p->change.solver = solver;
  SolverSettings made = solver;
  made.realTime = made.realTime || lanes_[lane].plant->realTime();
  p->controller = makeController(s, made, lanes_[lane].settings.substeps);  // throws for settings it refuses
  std::lock_guard lock(mutex_);
  pending_[std::size_t(lane)] = std::move(p);
}

}  // namespace wmr
