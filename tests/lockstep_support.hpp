#pragma once
// Test doubles for runs of several lanes (tests/test_lockstep.cpp): an observer that logs the
// order of its calls, plants that fault or claim real time, a controller that notes the
// thread of each solve, and a run on a thread of its own.
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include <QString>

#include "core/control/controller.hpp"
#include "core/experiment/runner.hpp"
#include "core/simulation/simulator.hpp"

namespace wmr::testing {

// Counts per lane and keeps the order of the calls.
class Log final : public RunObserver {
 public:
  explicit Log(int lanes) : steps(std::size_t(lanes)), finished(std::size_t(lanes)) {}
  void onRunStarted(int lane, const Scenario&, const std::string&) override { add("start", lane, -1); }
  void onStep(int lane, const StepRecord& r) override {
    ++steps[std::size_t(lane)];
    add("step", lane, r.k);
  }
  void onRunFinished(int lane, const RunOutcome&) override {
    finished[std::size_t(lane)] = true;
    add("end", lane, -1);
  }
  int stepsOf(int lane) const { return steps[std::size_t(lane)].load(); }
  std::vector<std::atomic<int>> steps;
  std::vector<std::atomic<bool>> finished;
  std::vector<QString> events;  // written on the runner's thread; read after run()

 private:
  void add(const char* what, int lane, int k) {
    events.push_back(QString("%1 %2%3").arg(what).arg(lane).arg(k >= 0 ? QString(" %1").arg(k) : QString()));
  }
};

// The simulator with faults on demand: at reset, or from a given step on.
class FaultyPlant final : public Plant {
 public:
  explicit FaultyPlant(int failAtStep, bool failAtReset = false)
      : failAt_(failAtStep), failAtReset_(failAtReset) {}
  std::string name() const override { return "faulty simulator"; }
  Measurement reset(const Pose& start) override {
    Measurement m = sim_.reset(start);
    if (failAtReset_) m.ok = false, m.error = "no link at start";
    return m;
  }
  Measurement step(const Control& u, double dt) override {
    Measurement m = sim_.step(u, dt);
    if (++steps_ >= failAt_) m.ok = false, m.error = "link lost";
    return m;
  }
  void stop() noexcept override {
    stopped = true;
    sim_.stop();
  }
  std::atomic<bool> stopped{false};

 private:
  Simulator sim_;
  int failAt_, steps_ = 0;
  bool failAtReset_;
};

// A simulator that claims to take dt of wall clock per step, as a robot does.
class RealTimeSimulator final : public Plant {
 public:
  std::string name() const override { return "real-time simulator"; }
  Measurement reset(const Pose& start) override { return sim_.reset(start); }
  Measurement step(const Control& u, double dt) override { return sim_.step(u, dt); }
  void stop() noexcept override { sim_.stop(); }
  bool realTime() const override { return true; }

 private:
  Simulator sim_;
};

// The NMPC, noting the thread of every solve.
class ThreadNoting final : public Controller {
 public:
  explicit ThreadNoting(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  StepResult solve(const State& x, double t, const Reference& ref) override {
    threads.push_back(std::this_thread::get_id());
    return inner_->solve(x, t, ref);
  }
  void reset() override { inner_->reset(); }
  std::string describe() const override { return inner_->describe(); }
  std::vector<std::thread::id> threads;

 private:
  std::unique_ptr<Controller> inner_;
};

// runAll() on a thread of its own, joined (after a stop) whatever the test's fate.
struct Background {
  ClosedLoopRunner& runner;
  std::vector<RunOutcome> outs;
  std::atomic<bool> done{false};
  std::thread thread;
  explicit Background(ClosedLoopRunner& r) : runner(r) {
    thread = std::thread([this] {
      outs = runner.runAll();
      done = true;
    });
  }
  ~Background() {
    runner.stop();
    thread.join();
  }
};

}  // namespace wmr::testing
