// A paused run takes a new controller from its next step (ClosedLoopRunner::changeController):
// design, N, Q, R, alpha, beta and the solver; the step is marked in the records and reported
// to observers, and settings that cannot change mid-run are refused with the run unharmed.
#include <QtTest>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "core/experiment/controller_factory.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimed;
using wmr::testing::untimedRun;

namespace {

// Copies what the runner's thread reports, for the test's thread to wait on.
class Watch final : public RunObserver {
 public:
  void onControllerChanged(int lane, const ControllerChange& c) override {
    std::lock_guard lock(m_);
    events_.push_back("change " + std::to_string(lane) + " k=" + std::to_string(c.k));
  }
  void onStep(int lane, const StepRecord& r) override {
    {
      std::lock_guard lock(m_);
      events_.push_back("step " + std::to_string(lane) + " k=" + std::to_string(r.k));
      ++steps_;
    }
    cv_.notify_all();
  }
  void waitForSteps(int n) {
    std::unique_lock lock(m_);
    cv_.wait(lock, [&] { return steps_ >= n; });
  }
  std::vector<std::string> events() {
    std::lock_guard lock(m_);
    return events_;
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::vector<std::string> events_;
  int steps_ = 0;
};

Scenario shortParking() {
  Scenario s = *findScenario("forward-90");
  s.design = TerminalDesign::Equality;
  s.duration = 3.0;  // 10 steps of 0.3 s
  return s;
}

}  // namespace

class TestRunEdits : public QObject {
  Q_OBJECT
 private slots:
  // Three steps with the equality design on Ipopt and N = 30, then the region design on the
  // structured solver with N = 20 and other weights and gains: step 3 is the first of the new
  // controller, and it is exactly what a new controller of those settings solves there.
  void pausedRunTakesTheNewControllerFromItsNextStep() {
    const Scenario s = shortParking();
    SolverSettings ipopt = untimed();
    ipopt.solver = SolverKind::Ipopt;
    Simulator sim;
    ClosedLoopRunner runner(untimedRun(s, ipopt), sim);
    Watch watch;
    runner.addObserver(&watch);
    runner.pause();
    std::vector<RunOutcome> out;
    std::thread loop([&] { out = runner.runAll(); });
    for (int k = 1; k <= 3; ++k) {
      runner.stepOnce();
      watch.waitForSteps(k);
    }
    Scenario edited = s;
    edited.design = TerminalDesign::Region;
    edited.N = 20;
    edited.weights.q11 = 2.0;
    edited.gains.alpha = 5.0;
    SolverSettings riccati = untimed();
    riccati.solver = SolverKind::Riccati;
    runner.changeController(0, edited, riccati);
    runner.resume();
    loop.join();

    QCOMPARE(int(out.front().end), int(RunEnd::Completed));
    const auto& rec = runner.records();
    QCOMPARE(int(rec.size()), s.steps());
    for (const StepRecord& r : rec) {
      QCOMPARE(r.controllerChanged, r.k == 3);
      if (!r.solve.failed()) QCOMPARE(int(r.solve.predictedStates.size()), (r.k < 3 ? s.N : 20) + 1);
    }
    QCOMPARE(int(runner.changes().size()), 1);
    const ControllerChange& c = runner.changes().front();
    QCOMPARE(c.k, 3);
    QCOMPARE(c.t, 3 * s.dt);
    QVERIFY(c.scenario.design == TerminalDesign::Region);
    QCOMPARE(c.scenario.N, 20);
    QCOMPARE(c.scenario.weights.q11, 2.0);
    QCOMPARE(c.scenario.gains.alpha, 5.0);
    QVERIFY(c.solver.solver == SolverKind::Riccati);
    QVERIFY(runner.scenario().design == TerminalDesign::Region);
    // The change's step, solved by a new controller of the new settings at the same state.
    auto fresh = makeController(c.scenario, riccati);
    const auto ref = s.reference.make();
    const StepResult again = fresh->solve(rec[3].x, rec[3].t, *ref);
    QCOMPARE(again.u[0], rec[3].solve.u[0]);
    QCOMPARE(again.u[1], rec[3].solve.u[1]);
    // Observers hear of the change before the step it applies to.
    const auto ev = watch.events();
    const auto at = std::find(ev.begin(), ev.end(), "change 0 k=3");
    QVERIFY(at != ev.end());
    QCOMPARE(*(at + 1), std::string("step 0 k=3"));
    QCOMPARE(*(at - 1), std::string("step 0 k=2"));
  }

  // What the plant, the reference or the time grid were made with cannot change, and
  // settings no solver takes are refused: the call throws and the run goes on as it was.
  void refusedChangesLeaveTheRunAsItWas_data() {
    QTest::addColumn<QString>("what");
    QTest::addColumn<QString>("words");
    QTest::newRow("dt") << "dt" << "dt";
    QTest::newRow("duration") << "duration" << "duration";
    QTest::newRow("bounds") << "v_max" << "input bounds (21)";
    QTest::newRow("goal") << "goal" << "reference";
    QTest::newRow("N = 0") << "N" << "N";
  }
  void refusedChangesLeaveTheRunAsItWas() {
    QFETCH(QString, what);
    QFETCH(QString, words);
    const Scenario s = shortParking();
    Simulator sim;
    ClosedLoopRunner runner(untimedRun(s), sim);
    Watch watch;
    runner.addObserver(&watch);
    runner.pause();
    std::thread loop([&] { runner.runAll(); });
    runner.stepOnce();
    watch.waitForSteps(1);
    Scenario bad = s;
    SolverSettings o = untimed();
    if (what == "dt") bad.dt = 0.2;
    if (what == "duration") bad.duration = 6.0;
    if (what == "v_max") bad.bounds.v_max = 0.2;
    if (what == "goal") bad.reference.goal.x = 1.0;
    if (what == "N") bad.N = 0;
    QString error;
    try {
      runner.changeController(0, bad, o);
    } catch (const std::invalid_argument& e) {
      error = QString::fromUtf8(e.what());
    }
    QVERIFY2(error.contains(words), qPrintable(error));
    runner.resume();
    loop.join();
    QCOMPARE(int(runner.records().size()), s.steps());
    QVERIFY(runner.changes().empty());
    for (const StepRecord& r : runner.records()) {
      QVERIFY(!r.controllerChanged);
      if (!r.solve.failed()) QCOMPARE(int(r.solve.predictedStates.size()), s.N + 1);
    }
  }

  // Compare mode: a change for one lane leaves the other lane's controller alone.
  void oneLaneChangesTheOtherKeepsItsOwn() {
    Scenario eq = shortParking();
    Scenario reg = eq;
    reg.design = TerminalDesign::Region;
    Simulator a, b;
    std::vector<RunLane> lanes;
    lanes.emplace_back(untimedRun(eq), a);
    lanes.emplace_back(untimedRun(reg), b);
    ClosedLoopRunner runner(std::move(lanes));
    Watch watch;
    runner.addObserver(&watch);
    runner.pause();
    std::thread loop([&] { runner.runAll(); });
    runner.stepOnce();
    watch.waitForSteps(2);
    Scenario shorter = reg;
    shorter.N = 15;
    runner.changeController(1, shorter, untimed());
    runner.resume();
    loop.join();
    QVERIFY(runner.changes(0).empty());
    QCOMPARE(int(runner.changes(1).size()), 1);
    QCOMPARE(runner.changes(1).front().k, 1);
    const StepRecord& last0 = runner.records(0).back();
    const StepRecord& last1 = runner.records(1).back();
    if (!last0.solve.failed()) QCOMPARE(int(last0.solve.predictedStates.size()), eq.N + 1);
    if (!last1.solve.failed()) QCOMPARE(int(last1.solve.predictedStates.size()), 16);
  }
};

QTEST_GUILESS_MAIN(TestRunEdits)
#include "test_run_edits.moc"
