#pragma once
// The closed loop: at every dt, measure, solve the NMPC, apply the control to the plant. A
// run has one lane or several (compare mode: one per design), each a scenario, its plant
// and its controller, advanced in lock step: every lane's step k before any lane's step
// k + 1, so that pausing, stepping, pacing and stopping act on all of them at once. The one
// runner of the CLI, the benchmark, the studies, the tests and the GUI.
//
// run() blocks on the calling thread; pause(), resume(), stepOnce(), stop() and setSpeed()
// may be called from any other thread. When every lane's solver may run in parallel
// (SolverSettings::solvesInParallel()) the lanes of a step solve at the same time on the
// runner's own threads, otherwise one after the other; either way each lane's records are
// bit for bit those of that lane run alone, since no lane reads another's state.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/control/controller.hpp"
#include "core/experiment/run_observer.hpp"
#include "core/experiment/step_record.hpp"
#include "core/settings/run_settings.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/plant.hpp"

namespace wmr {

// What the loop knows of a real link (docs/robot.md, "Timing of the link"). All off by
// default, and then a run is bit for bit what it was before they existed.
struct LinkOptions {
  // (1) The NMPC plans from the measured pose carried over its age (Measurement::age).
  bool poseAge = false;
  // (2) ... and on through this delay, s, over the commands sent and not yet applied
  // (CommandBuffer); 0: off; negative: the plant's default (Plant::defaultCommandDelay).
  double delay = 0.0;
  // (4) The control is rounded as the robot rounds it (whole mm/s and deg/s, inside
  // (21)) before it is recorded, sent and predicted with.
  bool roundCommands = false;
  bool any() const { return poseAge || delay != 0.0 || roundCommands; }
};

struct RunOptions {
  // Paced: one step per dt of wall-clock time divided by `speed`; otherwise as fast as
  // the solver goes. A real-time plant (a robot) paces itself.
  bool paced = false;
  double speed = 1.0;
  // False: the lanes solve one after the other even where they could overlap (the tests
  // compare both ways; results do not depend on it).
  bool parallelLanes = true;
  // False: records() stays empty, the observers alone see each step, so that memory stays
  // flat however long the run (the CLI streams its log and keeps SampleRecorder's samples).
  bool keepRecords = true;
  LinkOptions link;
};

// One closed loop of a run: its settings whole (the scenario with the lane's design, the
// solver, the model's substeps, and the simulator's effects its plant was made with), its
// plant and its controller. The plant is borrowed and must outlive the runner.
struct RunLane {
  RunLane(RunSettings s, Plant& p, std::unique_ptr<Controller> c = nullptr)
      : settings(std::move(s)), plant(&p), controller(std::move(c)) {}
  RunSettings settings;
  Plant* plant;
  // Null: run() builds makeController(settings.scenario, settings.solver, settings.substeps)
  // anew. Given: run() reset()s it first; it must solve as settings.solver says, whose
  // solvesInParallel() decides whether the lanes may overlap.
  std::unique_ptr<Controller> controller;
};

enum class RunnerState { Idle, Running, Paused, Finished };

class ClosedLoopRunner {
 public:
  // The ordinary run: one lane.
  ClosedLoopRunner(RunSettings settings, Plant& plant, RunOptions options = {});
  // Several lanes in lock step; at least one.
  explicit ClosedLoopRunner(std::vector<RunLane> lanes, RunOptions options = {});

  void addObserver(RunObserver* o) { observers_.push_back(o); }
  // Runs every lane to its end: one outcome per lane, in lane order. Throws what building a
  // controller throws (std::invalid_argument), before any plant moved.
  std::vector<RunOutcome> runAll();
  // runAll() for one lane: lane 0's outcome.
  RunOutcome run() { return runAll().front(); }

  void pause();
  void resume();
  void stepOnce();  // while paused: run exactly one more step of every lane still running
  void stop();      // every lane still running ends as Stopped
  // As stop(), the lanes ending as Interrupted with `why` ("SIGINT (Ctrl-C)"): a signal to the
  // program, not the user's Stop. Safe from any thread, not from a signal handler.
  void interrupt(std::string why);
  void setSpeed(double speed);
  // A paused run's edit (docs/user-guide.md, "Editing while paused"): from the lane's next
  // step on it solves with `settings`' design, N, Q, R, alpha and beta and with `solver`, on
  // a controller built here, on the calling thread, so that settings no solver takes throw
  // std::invalid_argument now and the run goes on as it was. The run's time grid and plant
  // stay: a `settings` whose dt, duration, reference, start or bounds (21) differ from the
  // lane's throws too. A later call before that step replaces an earlier one; a lane that
  // has ended ignores it. Safe from any thread while runAll() runs.
  void changeController(int lane, const Scenario& settings, const SolverSettings& solver);
  RunnerState state() const { return state_.load(); }

  int laneCount() const { return int(lanes_.size()); }
  // A lane's settings: as it started, then as the last controller change left them.
  const RunSettings& settings(int lane = 0) const { return lanes_.at(lane).settings; }
  const Scenario& scenario(int lane = 0) const { return lanes_.at(lane).settings.scenario; }
  // A lane's recorded steps; read them after run() returned (or from an observer).
  const std::vector<StepRecord>& records(int lane = 0) const { return records_.at(lane); }
  // A lane's controller changes, in the order they took effect; read after run() returned.
  const std::vector<ControllerChange>& changes(int lane = 0) const { return changes_.at(lane); }
  // Whether the lanes' solves overlap in time (the options allow it and so does the solver).
  bool solvesInParallel() const;
  // The delay a lane's prediction runs through, s, once run() has reset its plant (a
  // negative LinkOptions::delay resolved to the plant's default).
  double predictionDelay(int lane = 0) const { return delays_.at(lane); }

 private:
  struct LaneRun;
  class Pacer;
  // Blocks while paused (then sets `waited`); false when the run must stop.
  bool waitToProceed(bool& waited);
  void finish(int lane, LaneRun& r, RunEnd end, std::string message);
  void finishStopped(int lane, LaneRun& r);  // as the first stop() or interrupt() said
  void stop(RunEnd end, std::string why);
  // Waits for the paced end of a step; stop() and setSpeed() cut the wait short.
  void paceUntil(Pacer& pacer, std::chrono::steady_clock::time_point due);

  std::vector<RunLane> lanes_;
  RunOptions options_;
  std::vector<RunObserver*> observers_;
  std::vector<std::vector<StepRecord>> records_;
  std::vector<double> delays_;
  std::vector<std::vector<ControllerChange>> changes_;
  struct PendingChange {
    ControllerChange change;  // k and t filled in when it takes effect
    std::unique_ptr<Controller> controller;
  };
  std::vector<std::unique_ptr<PendingChange>> pending_;  // per lane, under mutex_

  std::mutex mutex_;
  std::condition_variable cv_;
  bool paused_ = false;
  int stepsGranted_ = 0;
  std::atomic<bool> stop_{false};
  RunEnd stopEnd_ = RunEnd::Stopped;  // under mutex_
  std::string stopMessage_;           // under mutex_
  std::atomic<double> speed_{1.0};
  int speedChanges_ = 0;  // under mutex_
  std::atomic<RunnerState> state_{RunnerState::Idle};
};

}  // namespace wmr
