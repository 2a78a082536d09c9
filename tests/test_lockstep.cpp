// Several lanes in one ClosedLoopRunner (compare mode: one per design), in lock step: each
// lane's records equal that lane run alone, whether the lanes solve in parallel or one after
// the other; pause and stepOnce act on every lane; stop ends them all; a faulting plant ends
// its own lane only; a change of speed reaches a paced run at once. No assertion times
// anything: the solves have no deadline (untimed()), so machine load never changes a result.
#include <QtTest>

#include <algorithm>
#include <thread>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/lockstep_support.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimed;
using wmr::testing::untimedRun;
using namespace wmr::testing;

namespace {

// Generous: a failure here means a wait that never ended, not a slow machine.
constexpr int kLiveness = 120000;

std::vector<Scenario> compareLanes(const char* name, double duration = 0.0) {
  std::vector<Scenario> lanes;
  for (const TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region}) {
    Scenario s = *findScenario(name);
    s.design = d;
    if (duration > 0.0) s.duration = duration;
    lanes.push_back(s);
  }
  return lanes;
}

// Empty when a and b are the same steps bit for bit (all but the solve time, each lane's own).
QString firstDifference(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
  if (a.size() != b.size()) return QString("%1 steps vs %2").arg(a.size()).arg(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const StepRecord &p = a[i], &q = b[i];
    const auto at = [&](const char* what) { return QString("step %1: %2 differs").arg(i).arg(what); };
    if (p.k != q.k || p.t != q.t) return at("k or t");
    if (p.x != q.x) return at("x");
    if (p.xe != q.xe) return at("x_e");
    if (p.u != q.u) return at("u");
    if (p.solve.u != q.solve.u || p.solve.status != q.solve.status) return at("the solver's u or status");
    if (p.solve.iterations != q.solve.iterations || p.solve.cost != q.solve.cost) return at("iterations or cost");
    if (p.solve.predictedStates != q.solve.predictedStates) return at("the predicted states");
    if (p.solve.predictedControls != q.solve.predictedControls) return at("the predicted controls");
  }
  return {};
}

std::vector<StepRecord> alone(const Scenario& s, const RunOptions& ro = {},
                              const SolverSettings& solver = wmr::testing::untimed()) {
  Simulator sim;
  ClosedLoopRunner runner(untimedRun(s, solver), sim, ro);
  const RunOutcome out = runner.run();
  if (out.end != RunEnd::Completed) qWarning("alone: %s", out.message.c_str());
  return runner.records();
}

}  // namespace

class TestLockstep : public QObject {
  Q_OBJECT
 private slots:
  // Compare mode's two lanes against the same two designs run alone, over the whole run.
  void lanesEqualSingleRuns_data() {
    QTest::addColumn<QString>("linearSolver");
    QTest::addColumn<bool>("parallelLanes");
    QTest::newRow("ldl, parallel") << "ldl" << true;
    QTest::newRow("ldl, sequential") << "ldl" << false;
    // With MUMPS on Ipopt 3.11 the runner solves the lanes one after the other by itself.
    QTest::newRow("mumps") << "mumps" << true;
  }
  void lanesEqualSingleRuns() {
    QFETCH(QString, linearSolver);
    QFETCH(bool, parallelLanes);
    RunOptions ro;
    SolverSettings solver;
    solver.ipopt.linearSolver = linearSolver.toStdString();
    ro.parallelLanes = parallelLanes;
    const std::vector<Scenario> scenarios = compareLanes("forward-90");

    Simulator a, b;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0], solver), a);
    lanes.emplace_back(untimedRun(scenarios[1], solver), b);
    ClosedLoopRunner runner(std::move(lanes), ro);
    QCOMPARE(runner.solvesInParallel(), parallelLanes && solver.solvesInParallel());
    Log log(2);
    runner.addObserver(&log);
    const std::vector<RunOutcome> outs = runner.runAll();
    QCOMPARE(int(outs.size()), 2);
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(int(outs[std::size_t(i)].end), int(RunEnd::Completed));
      QCOMPARE(outs[std::size_t(i)].steps, scenarios[std::size_t(i)].steps());
      QCOMPARE(int(runner.records(i).size()), scenarios[std::size_t(i)].steps());
      const QString diff = firstDifference(runner.records(i), alone(scenarios[std::size_t(i)], ro, solver));
      QVERIFY2(diff.isEmpty(), qPrintable(QString("lane %1: %2").arg(i).arg(diff)));
      for (const StepRecord& r : runner.records(i)) QVERIFY(r.solve.solveMs > 0.0);
    }
    // Lock step, seen by the observer: step k of both lanes before step k + 1 of either.
    QCOMPARE(log.events.front(), QString("start 0"));
    QCOMPARE(log.events[1], QString("start 1"));
    QCOMPARE(log.events[2], QString("step 0 0"));
    QCOMPARE(log.events[3], QString("step 1 0"));
    QCOMPARE(log.events[4], QString("step 0 1"));
    QCOMPARE(log.events.back(), QString("end 1"));
  }

  // Parallel: lane 1 solves on the runner's worker, lane 0 on the caller's thread; sequential:
  // every solve on the caller's thread.
  void parallelSolvesRunOnTheRunnersThreads_data() {
    QTest::addColumn<bool>("parallelLanes");
    QTest::newRow("parallel") << true;
    QTest::newRow("sequential") << false;
  }
  void parallelSolvesRunOnTheRunnersThreads() {
    QFETCH(bool, parallelLanes);
    RunOptions ro;
    ro.parallelLanes = parallelLanes;
    const std::vector<Scenario> scenarios = compareLanes("forward-90", 3.0);
    Simulator a, b;
    auto c0 = std::make_unique<ThreadNoting>(makeController(scenarios[0], wmr::testing::untimed()));
    auto c1 = std::make_unique<ThreadNoting>(makeController(scenarios[1], wmr::testing::untimed()));
    ThreadNoting *n0 = c0.get(), *n1 = c1.get();
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0]), a, std::move(c0));
    lanes.emplace_back(untimedRun(scenarios[1]), b, std::move(c1));
    ClosedLoopRunner runner(std::move(lanes), ro);
    QCOMPARE(runner.solvesInParallel(), parallelLanes);
    const std::vector<RunOutcome> outs = runner.runAll();
    QCOMPARE(int(outs[1].end), int(RunEnd::Completed));
    QCOMPARE(int(n0->threads.size()), 10);
    QCOMPARE(int(n1->threads.size()), 10);
    const auto me = std::this_thread::get_id();
    for (int k = 0; k < 10; ++k) {
      QVERIFY(n0->threads[std::size_t(k)] == me);
      QCOMPARE(n1->threads[std::size_t(k)] == me, !parallelLanes);
    }
    // The controllers the lanes brought give the records makeController's give.
    QVERIFY(firstDifference(runner.records(1), alone(scenarios[1], ro)).isEmpty());
  }

  // Paused from the start: nothing moves; each stepOnce() is exactly one step of every lane;
  // stop() then ends both lanes as stopped after those steps.
  void pauseThenStepOnceAdvancesEveryLane() {
    const std::vector<Scenario> scenarios = compareLanes("forward-90");
    Simulator a, b;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0]), a);
    lanes.emplace_back(untimedRun(scenarios[1]), b);
    ClosedLoopRunner runner(std::move(lanes));
    Log log(2);
    runner.addObserver(&log);
    runner.pause();
    Background run(runner);
    QTRY_COMPARE_WITH_TIMEOUT(runner.state(), RunnerState::Paused, kLiveness);
    QCOMPARE(log.stepsOf(0) + log.stepsOf(1), 0);

    runner.stepOnce();
    QTRY_VERIFY_WITH_TIMEOUT(log.stepsOf(0) == 1 && log.stepsOf(1) == 1, kLiveness);
    // The state went to Running before the step's first solve: Paused now is the next wait.
    QTRY_COMPARE_WITH_TIMEOUT(runner.state(), RunnerState::Paused, kLiveness);
    QCOMPARE(log.stepsOf(0), 1);
    QCOMPARE(log.stepsOf(1), 1);

    runner.stepOnce();
    runner.stepOnce();
    QTRY_VERIFY_WITH_TIMEOUT(log.stepsOf(0) == 3 && log.stepsOf(1) == 3, kLiveness);
    QTRY_COMPARE_WITH_TIMEOUT(runner.state(), RunnerState::Paused, kLiveness);
    QCOMPARE(log.stepsOf(0), 3);
    QCOMPARE(log.stepsOf(1), 3);

    runner.stop();
    QTRY_VERIFY_WITH_TIMEOUT(run.done.load(), kLiveness);
    QCOMPARE(runner.state(), RunnerState::Finished);
    for (int i = 0; i < 2; ++i) {
      const RunOutcome& out = run.outs[std::size_t(i)];
      QCOMPARE(int(out.end), int(RunEnd::Stopped));
      QCOMPARE(QString::fromStdString(out.message), QString("stopped by the user"));
      QCOMPARE(out.steps, 3);
      QCOMPARE(int(runner.records(i).size()), 3);
      QVERIFY(log.finished[std::size_t(i)].load());
    }
    QCOMPARE(a.trueVelocity(), Control(0, 0));  // both plants at a standstill
    QCOMPARE(b.trueVelocity(), Control(0, 0));
    // The steps granted are the first steps of the run alone.
    RunOptions ro;
    std::vector<StepRecord> first = alone(scenarios[1], ro);
    first.resize(3);
    QVERIFY(firstDifference(runner.records(1), first).isEmpty());
  }

  // stop() while running, from another thread: every lane ends as stopped at the same step.
  void stopEndsAllLanes() {
    const std::vector<Scenario> scenarios = compareLanes("forward-90");
    Simulator a, b;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0]), a);
    lanes.emplace_back(untimedRun(scenarios[1]), b);
    RunOptions ro;
    ro.paced = true;  // slow enough (10 s of run per second) to be stopped mid-run
    ro.speed = 10.0;
    ClosedLoopRunner runner(std::move(lanes), ro);
    Log log(2);
    runner.addObserver(&log);
    Background run(runner);
    QTRY_VERIFY_WITH_TIMEOUT(log.stepsOf(1) >= 3, kLiveness);
    runner.stop();
    QTRY_VERIFY_WITH_TIMEOUT(run.done.load(), kLiveness);
    QCOMPARE(int(run.outs[0].end), int(RunEnd::Stopped));
    QCOMPARE(int(run.outs[1].end), int(RunEnd::Stopped));
    QCOMPARE(run.outs[0].steps, run.outs[1].steps);  // lock step
    QVERIFY(run.outs[0].steps >= 3 && run.outs[0].steps < scenarios[0].steps());
    QCOMPARE(runner.records(0).size(), runner.records(1).size());

    // Stopped from an observer, on the runner's own thread, at lane 0's step 5: both lanes
    // have 6 steps, the plants were not stepped after it.
    class StopAt final : public RunObserver {
     public:
      explicit StopAt(ClosedLoopRunner& r) : r_(r) {}
      void onStep(int lane, const StepRecord& rec) override {
        if (lane == 0 && rec.k == 5) r_.stop();
      }

     private:
      ClosedLoopRunner& r_;
    };
    Simulator c, d;
    std::vector<RunLane> again;
    again.emplace_back(untimedRun(scenarios[0]), c);
    again.emplace_back(untimedRun(scenarios[1]), d);
    ClosedLoopRunner second(std::move(again));
    StopAt stopper(second);
    second.addObserver(&stopper);
    const std::vector<RunOutcome> outs = second.runAll();
    for (int i = 0; i < 2; ++i) {
      QCOMPARE(int(outs[std::size_t(i)].end), int(RunEnd::Stopped));
      QCOMPARE(outs[std::size_t(i)].steps, 6);
      QCOMPARE(int(second.records(i).size()), 6);
      QCOMPARE(outs[std::size_t(i)].finalState, second.records(i).back().x);  // not stepped again
    }
  }

  // A plant that faults ends its own lane, with its message; the other lane goes on to the
  // end, step for step as if it ran alone. Also when the plant fails to start.
  void faultingPlantLeavesTheOtherLaneRunning_data() {
    QTest::addColumn<bool>("atReset");
    QTest::newRow("mid-run") << false;
    QTest::newRow("at reset") << true;
  }
  void faultingPlantLeavesTheOtherLaneRunning() {
    QFETCH(bool, atReset);
    const std::vector<Scenario> scenarios = compareLanes("forward-90", 6.0);  // 20 steps
    FaultyPlant faulty(4, atReset);
    Simulator sim;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0]), faulty);
    lanes.emplace_back(untimedRun(scenarios[1]), sim);
    const RunOptions ro{};
    ClosedLoopRunner runner(std::move(lanes), ro);
    Log log(2);
    runner.addObserver(&log);
    const std::vector<RunOutcome> outs = runner.runAll();

    QCOMPARE(int(outs[0].end), int(RunEnd::Faulted));
    QCOMPARE(QString::fromStdString(outs[0].message), QString(atReset ? "no link at start" : "link lost"));
    QCOMPARE(outs[0].steps, atReset ? 0 : 4);
    QCOMPARE(int(runner.records(0).size()), atReset ? 0 : 4);
    QVERIFY(faulty.stopped.load());
    QCOMPARE(int(outs[1].end), int(RunEnd::Completed));
    QCOMPARE(outs[1].steps, 20);
    QVERIFY(firstDifference(runner.records(1), alone(scenarios[1], ro)).isEmpty());
    // Lane 0 reported its end when it faulted, before lane 1's later steps.
    const auto at = [&](const QString& e) {
      return int(std::find(log.events.begin(), log.events.end(), e) - log.events.begin());
    };
    QVERIFY(at("end 0") < at(QString("step 1 %1").arg(atReset ? 0 : 4)));
    QCOMPARE(log.events.back(), QString("end 1"));
  }

  // Lanes of different lengths: the short one completes, the long one goes on.
  void shortLaneCompletesFirst() {
    std::vector<Scenario> scenarios = compareLanes("forward-90", 6.0);
    scenarios[0].duration = 3.0;
    Simulator a, b;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0]), a);
    lanes.emplace_back(untimedRun(scenarios[1]), b);
    ClosedLoopRunner runner(std::move(lanes));
    const std::vector<RunOutcome> outs = runner.runAll();
    QCOMPARE(int(outs[0].end), int(RunEnd::Completed));
    QCOMPARE(outs[0].steps, 10);
    QCOMPARE(int(outs[1].end), int(RunEnd::Completed));
    QCOMPARE(outs[1].steps, 20);
    QCOMPARE(a.trueVelocity(), Control(0, 0));
  }

  // Paced at a thousandth of real time a step would wait 300 s: a new speed takes effect
  // during that wait, and the run ends with the records of an unpaced one (pacing never
  // changes a result). A stop ends such a wait too.
  void speedChangeWhilePaced() {
    const std::vector<Scenario> scenarios = compareLanes("forward-90", 3.0);
    RunOptions ro;
    ro.paced = true;
    ro.speed = 1e-3;
    Simulator a, b;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(scenarios[0]), a);
    lanes.emplace_back(untimedRun(scenarios[1]), b);
    ClosedLoopRunner runner(std::move(lanes), ro);
    Log log(2);
    runner.addObserver(&log);
    {
      Background run(runner);
      QTRY_VERIFY_WITH_TIMEOUT(log.stepsOf(1) >= 1, kLiveness);
      runner.setSpeed(1e6);
      QTRY_VERIFY_WITH_TIMEOUT(run.done.load(), kLiveness);
      QCOMPARE(int(run.outs[0].end), int(RunEnd::Completed));
      QCOMPARE(int(run.outs[1].end), int(RunEnd::Completed));
    }
    RunOptions unpaced;
    for (int i = 0; i < 2; ++i)
      QVERIFY(firstDifference(runner.records(i), alone(scenarios[std::size_t(i)], unpaced)).isEmpty());

    Simulator c, d;
    std::vector<RunLane> again;
    again.emplace_back(untimedRun(scenarios[0]), c);
    again.emplace_back(untimedRun(scenarios[1]), d);
    ClosedLoopRunner slow(std::move(again), ro);
    Log slowLog(2);
    slow.addObserver(&slowLog);
    Background run(slow);
    QTRY_VERIFY_WITH_TIMEOUT(slowLog.stepsOf(1) >= 1, kLiveness);
    slow.stop();
    QTRY_VERIFY_WITH_TIMEOUT(run.done.load(), kLiveness);
    QCOMPARE(int(run.outs[0].end), int(RunEnd::Stopped));
    QCOMPARE(run.outs[1].steps, 1);
  }

  // A real-time plant (a robot) paces itself: the runner does not pace it a second time,
  // however slow the speed asked for.
  void realTimePlantIsNotPaced() {
    Scenario s = *findScenario("forward-90");
    s.duration = 3.0;
    RunOptions ro;
    ro.paced = true;
    ro.speed = 1e-3;
    RealTimeSimulator plant;
    ClosedLoopRunner runner(untimedRun(s), plant, ro);
    Background run(runner);
    QTRY_VERIFY_WITH_TIMEOUT(run.done.load(), kLiveness);
    QCOMPARE(int(run.outs[0].end), int(RunEnd::Completed));
    QCOMPARE(run.outs[0].steps, 10);
  }
};

QTEST_GUILESS_MAIN(TestLockstep)
#include "test_lockstep.moc"
