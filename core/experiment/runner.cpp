#include "core/experiment/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <utility>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/delay_prediction.hpp"
#include "core/experiment/lane_workers.hpp"
#include "core/model/unicycle.hpp"

namespace wmr {

namespace {

// Whatever happens in the loop (an exception included), every plant ends at a standstill
// and the runner reports itself finished.
struct EndOnExit {
  std::vector<RunLane>& lanes;
  std::atomic<RunnerState>& state;
  ~EndOnExit() {
    for (RunLane& l : lanes) l.plant->stop();
    state = RunnerState::Finished;
  }
};

}  // namespace

// One step per dt / speed of wall clock, against a moving origin, so that a change of
// speed or a pause does not make the loop sprint to catch up.
class ClosedLoopRunner::Pacer {
 public:
  using Clock = std::chrono::steady_clock;
  void restart() {
    origin_ = Clock::now();
    pacedTime_ = 0.0;
  }
  // When step k (0-based) of length dt ends.
  Clock::time_point due(double dt, double speed, int k) {
    pacedTime_ += dt / speed;
    // Capped before the conversion to nanoseconds, which overflows past 292 years (a
    // speed of 1e-300 would otherwise not pace at all); an hour per step is already
    // more than a user can mean (limits::kSpeed).
    const double wait = std::min(pacedTime_, 3600.0 * (k + 1));
    return origin_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wait));
  }

 private:
  Clock::time_point origin_ = Clock::now();
  double pacedTime_ = 0.0;  // simulated seconds, scaled by speed, since origin_
};

// A lane while run() runs.
struct ClosedLoopRunner::LaneRun {
  std::unique_ptr<Controller> made;  // when the lane brought none
  Controller* controller = nullptr;
  std::unique_ptr<Reference> ref;
  Measurement meas;
  Measurement lastGood;  // the newest measurement with ok: a fault's own carries nothing
  StepRecord rec;  // the current step's, until it moves into the records
  Control u = Control::Zero();  // the current step's control, finite and inside (21)
  CommandBuffer sent;           // (2): the commands sent, with the lane's delay
  RunOutcome out;
  bool running = true;
  bool changed = false;  // the controller was replaced before this step
};

ClosedLoopRunner::ClosedLoopRunner(RunSettings settings, Plant& plant, RunOptions options)
    : ClosedLoopRunner([&] {
        std::vector<RunLane> one;
        one.emplace_back(std::move(settings), plant);
        return one;
      }(), options) {}

ClosedLoopRunner::ClosedLoopRunner(std::vector<RunLane> lanes, RunOptions options)
    : lanes_(std::move(lanes)), options_(std::move(options)), records_(lanes_.size()),
      delays_(lanes_.size(), 0.0), changes_(lanes_.size()), pending_(lanes_.size()) {
  if (lanes_.empty()) throw std::invalid_argument("a run needs at least one lane");
  for (const RunLane& l : lanes_)
    if (!l.plant) throw std::invalid_argument("a lane needs a plant");
  setSpeed(options_.speed);
}

bool ClosedLoopRunner::solvesInParallel() const {
  return lanes_.size() > 1 && options_.parallelLanes &&
         std::all_of(lanes_.begin(), lanes_.end(), [](const RunLane& l) { return l.settings.solver.solvesInParallel(); });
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

void ClosedLoopRunner::paceUntil(Pacer& pacer, std::chrono::steady_clock::time_point due) {
  const auto now = std::chrono::steady_clock::now();
  if (due <= now) {
    if (now - due > std::chrono::milliseconds(200)) pacer.restart();  // late steps are not caught up
    return;
  }
  // A wait, not a sleep: stop() and setSpeed() end it (at speed 0.1 a step waits 3 s).
  std::unique_lock lock(mutex_);
  const int changes = speedChanges_;
  cv_.wait_until(lock, due, [&] { return stop_ || speedChanges_ != changes; });
  if (speedChanges_ != changes) pacer.restart();  // the new speed counts from now
}

void ClosedLoopRunner::finishStopped(int lane, LaneRun& r) {
  RunEnd end;
  std::string message;
  {
    std::lock_guard lock(mutex_);
    end = stopEnd_;
    message = stopMessage_;
  }
  finish(lane, r, end, std::move(message));
}

void ClosedLoopRunner::finish(int lane, LaneRun& r, RunEnd end, std::string message) {
  r.running = false;
  r.out.end = end;
  r.out.message = std::move(message);
  r.out.finalTime = r.out.steps * lanes_[lane].settings.scenario.dt;
  // After a fault, the robot's last report and the last command sent are different things:
  // both are kept (the robot may have been driving when its link froze).
  const Measurement& last = r.meas.ok ? r.meas : r.lastGood;
  r.out.finalState = last.x;
  r.out.finalVelocity = last.velocity;
  r.out.lastCommand = r.u;
  r.out.realTimePlant = lanes_[lane].plant->realTime();
  lanes_[lane].plant->stop();  // at once: the other lanes may go on for long
  for (RunObserver* o : observers_) o->onRunFinished(lane, r.out);
}

std::vector<RunOutcome> ClosedLoopRunner::runAll() {
  const int n = laneCount();
  state_ = RunnerState::Running;
  EndOnExit guard{lanes_, state_};
  for (auto& r : records_) r.clear();
  for (auto& c : changes_) c.clear();

  std::vector<LaneRun> runs(n);
  for (int i = 0; i < n; ++i) {
    RunLane& l = lanes_[i];
    LaneRun& r = runs[i];
    r.ref = l.settings.scenario.reference.make();
    if (l.controller) {
      l.controller->reset();
      r.controller = l.controller.get();
    } else {
      // A robot keeps a real-time schedule whatever the options say: its solves keep the
      // real-time limit (SolverSettings::wallClockLimit).
      SolverSettings solver = l.settings.solver;
      solver.realTime = solver.realTime || l.plant->realTime();
      r.made = makeController(l.settings.scenario, solver, l.settings.substeps);
      r.controller = r.made.get();
    }
  }
  for (int i = 0; i < n; ++i)
    for (RunObserver* o : observers_) o->onRunStarted(i, lanes_[i].settings.scenario,
                                                      lanes_[i].plant->name());

  int realTime = 0;
  for (const RunLane& l : lanes_) realTime += l.plant->realTime() ? 1 : 0;
  const bool parallelSolves = solvesInParallel();
  // A simulator's step takes microseconds: handing it to a thread costs more. Robots step in
  // parallel, each waiting out its own dt, or two of them would take 2 dt per step.
  const bool parallelPlants = realTime > 1;
  LaneWorkers workers(parallelSolves || parallelPlants ? n - 1 : 0);
  std::vector<int> active;  // the lanes still running at this step
  const auto forActive = [&](bool parallel, const auto& job) {
    if (parallel && active.size() > 1) {
      workers.forEach(int(active.size()), [&](int j) { job(active[j]); });
    } else {
      for (int i : active) job(i);
    }
  };

  for (int i = 0; i < n; ++i) {
    LaneRun& r = runs[i];
    r.meas = lanes_[i].plant->reset(lanes_[i].settings.scenario.start);
    if (r.meas.ok) r.lastGood = r.meas;
    // After reset(): a robot's default delay depends on the peer its handshake named.
    const double d = options_.link.delay;
    delays_[i] = d < 0.0 ? lanes_[i].plant->defaultCommandDelay(lanes_[i].settings.scenario.dt) : d;
    r.sent = CommandBuffer(std::isfinite(delays_[i]) ? std::max(0.0, delays_[i]) : 0.0);
    delays_[i] = r.sent.delay();
    if (!r.meas.ok)
      finish(i, r, RunEnd::Faulted, r.meas.error.empty() ? "the plant failed to start" : r.meas.error);
  }

  Pacer pacer;
  for (int k = 0;; ++k) {
    active.clear();
    for (int i = 0; i < n; ++i) {
      LaneRun& r = runs[i];
      if (!r.running) continue;
      if (k >= lanes_[i].settings.scenario.steps()) finish(i, r, RunEnd::Completed, {});
      else active.push_back(i);
    }
    if (active.empty()) break;

    bool waited = false;
    if (!waitToProceed(waited)) {
      for (int i : active) finishStopped(i, runs[i]);
      break;
    }
    if (waited) pacer.restart();  // a pause is not lateness
    {
      // Edits made while paused take effect here, before any lane solves step k.
      std::lock_guard lock(mutex_);
      for (int i : active) {
        std::unique_ptr<PendingChange> p = std::move(pending_[std::size_t(i)]);
        if (!p) continue;
        LaneRun& r = runs[i];
        r.made = std::move(p->controller);
        r.controller = r.made.get();
        r.changed = true;
        lanes_[i].settings.scenario = p->change.scenario;
        lanes_[i].settings.solver = p->change.solver;
        p->change.k = k;
        p->change.t = k * lanes_[i].settings.scenario.dt;
        changes_[i].push_back(std::move(p->change));
      }
    }

    forActive(parallelSolves, [&](int i) {
      const Scenario& s = lanes_[i].settings.scenario;
      LaneRun& r = runs[i];
      StepRecord& rec = r.rec;
      rec = StepRecord{};
      rec.k = k;
      rec.t = k * s.dt;
      rec.x = r.meas.x;
      rec.ref = r.ref->at(rec.t);
      rec.xe = errorState(r.meas.x, rec.ref.pose());
      rec.poseAge = r.meas.age;
      rec.period = r.meas.period;
      const LinkOptions& link = options_.link;
      const double age = link.poseAge ? r.meas.age : 0.0;
      const double delay = r.sent.delay();
      if (age > 0.0 || delay > 0.0) {
        // (2): plan from where the robot will be when this command acts, on the
        // reference of that instant (docs/theory.md, "Prediction through the delay").
        rec.predicted = r.sent.predict(r.meas.x, r.meas.t - age, r.meas.t + delay);
        rec.solve = r.controller->solve(rec.predicted, rec.t + delay, *r.ref);
      } else {
        rec.predicted = r.meas.x;
        rec.solve = r.controller->solve(r.meas.x, rec.t, *r.ref);
      }
      rec.controllerChanged = std::exchange(r.changed, false);
      // The NMPC already guarantees (21); the runner checks again because the plant must
      // never see anything else.
      rec.u = s.bounds.clamp(rec.solve.u);
      if (link.roundCommands) rec.u = roundedAsRobot(rec.u, s.bounds);  // (4)
      r.u = rec.u;
      r.sent.sent(r.meas.t, rec.u);
    });
    // On this thread, in lane order: observers see the same sequence however the lanes solved.
    for (int i : active) {
      if (runs[i].rec.controllerChanged)
        for (RunObserver* o : observers_) o->onControllerChanged(i, changes_[i].back());
      for (RunObserver* o : observers_) o->onStep(i, runs[i].rec);
      if (runs[i].rec.solve.failed()) ++runs[i].out.failedSolves;
      if (options_.keepRecords) records_[i].push_back(std::move(runs[i].rec));
    }

    if (stop_) {
      for (int i : active) {
        LaneRun& r = runs[i];
        r.out.steps = k + 1;
        finishStopped(i, r);
      }
      break;
    }
    forActive(parallelPlants, [&](int i) {
      LaneRun& r = runs[i];
      r.meas = lanes_[i].plant->step(r.u, lanes_[i].settings.scenario.dt);
      if (r.meas.ok) r.lastGood = r.meas;
      r.out.steps = k + 1;
    });
    double dt = 0.0;
    bool paceable = true, going = false;
    for (int i : active) {
      LaneRun& r = runs[i];
      dt = std::max(dt, lanes_[i].settings.scenario.dt);
      paceable = paceable && !lanes_[i].plant->realTime();
      if (r.meas.ok) {
        going = true;
        continue;
      }
      // A robot's step that stop() cut short fails by design: that is the user's stop.
      if (stop_) finishStopped(i, r);
      else finish(i, r, RunEnd::Faulted, r.meas.error.empty() ? "the plant reported a fault" : r.meas.error);
    }
    // A robot paces itself; with lanes of different dt, none runs faster than its own.
    if (options_.paced && paceable && going) paceUntil(pacer, pacer.due(dt, speed_.load(), k));
  }

  std::vector<RunOutcome> outcomes;
  for (LaneRun& r : runs) outcomes.push_back(std::move(r.out));
  return outcomes;
}

}  // namespace wmr
