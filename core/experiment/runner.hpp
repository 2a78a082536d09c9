#pragma once
// The closed loop: at every dt, measure, solve the NMPC, apply the control to the plant.
// One runner serves the CLI, the benchmark, the tests and the GUI. run() blocks on the
// calling thread; pause(), resume(), stepOnce(), stop() and setSpeed() may be called from
// any other thread.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <vector>

#include "core/experiment/run_observer.hpp"
#include "core/experiment/step_record.hpp"
#include "core/nmpc/solver_options.hpp"
#include "core/scenario/scenario.hpp"
#include "core/simulation/plant.hpp"

namespace wmr {

struct RunOptions {
  // Paced: one step per dt of wall-clock time divided by `speed`; otherwise as fast as
  // the solver goes. A real-time plant (a robot) paces itself.
  bool paced = false;
  double speed = 1.0;
  SolverOptions solver;
  int substeps = 1;        // RK4 substeps of the NMPC's model
};

enum class RunnerState { Idle, Running, Paused, Finished };

class ClosedLoopRunner {
 public:
  ClosedLoopRunner(Scenario scenario, Plant& plant, RunOptions options = {});

  void addObserver(RunObserver* o) { observers_.push_back(o); }
  RunOutcome run();

  void pause();
  void resume();
  void stepOnce();  // while paused: run exactly one more step
  void stop();
  void setSpeed(double speed);
  RunnerState state() const { return state_.load(); }

  const Scenario& scenario() const { return scenario_; }
  // The recorded steps; read them after run() returned (or from an observer).
  const std::vector<StepRecord>& records() const { return records_; }

 private:
  // Blocks while paused (then sets `waited`); false when the run must stop.
  bool waitToProceed(bool& waited);

  Scenario scenario_;
  Plant& plant_;
  RunOptions options_;
  std::vector<RunObserver*> observers_;
  std::vector<StepRecord> records_;

  std::mutex mutex_;
  std::condition_variable cv_;
  bool paused_ = false;
  int stepsGranted_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<double> speed_{1.0};
  std::atomic<RunnerState> state_{RunnerState::Idle};
};

}  // namespace wmr
