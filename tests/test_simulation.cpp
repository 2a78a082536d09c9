// The embedded simulator's effects, one at a time, and the runner's threading contract.
#include <QtTest>
#include <thread>

#include "core/experiment/runner.hpp"
#include "core/model/angle.hpp"
#include "core/model/unicycle.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;

namespace {

class Counter final : public RunObserver {
 public:
  std::atomic<int> steps{0};
  std::atomic<bool> started{false}, finished{false};
  void onRunStarted(int, const Scenario&, const std::string&) override { started = true; }
  void onStep(int, const StepRecord&) override { ++steps; }
  void onRunFinished(int, const RunOutcome&) override { finished = true; }
};

}  // namespace

class TestSimulation : public QObject {
  Q_OBJECT
 private slots:
  void idealIsExact() {
    Simulator sim;
    sim.reset(Pose{0.1, 0.2, 0.3});
    const Measurement m = sim.step(Control(0.5, 0.4), 0.3);
    QVERIFY((m.x - exactUnicycle(State(0.1, 0.2, 0.3), Control(0.5, 0.4), 0.3)).norm() < 1e-12);
    QCOMPARE(m.t, 0.3);
    QVERIFY(m.ok);
  }

  void accelerationLimitsRamp() {
    SimulatorOptions o;
    o.accelerationLimits = true;
    Simulator sim(o);
    sim.reset(Pose{});
    const Measurement m = sim.step(Control(0.6, 0.7), 0.3);
    QVERIFY(std::abs(m.velocity(0) - 0.09) < 1e-9);          // 0.3 m/s^2 * 0.3 s
    QVERIFY(std::abs(m.velocity(1) - 1.74533 * 0.3) < 1e-6);  // 100 deg/s^2 * 0.3 s
    QVERIFY(std::abs(m.x(0) - 0.5 * 0.3 * 0.09) < 2e-3);       // a ramp covers half the distance
  }

  void delayQuantizationSlipNoise() {
    SimulatorOptions d;
    d.actuationDelay = true;
    Simulator delayed(d);
    delayed.reset(Pose{});
    QCOMPARE(delayed.step(Control(0.5, 0), 0.3).x(0), 0.0);  // the command arrives one step late
    QVERIFY(delayed.step(Control(0, 0), 0.3).x(0) > 0.14);

    QCOMPARE(Simulator::quantize(Control(0.12345, degToRad(10.4))), Control(0.123, degToRad(10)));

    SimulatorOptions sl;
    sl.slip = true;
    sl.slipSpread = 0.0;
    Simulator slipping(sl);
    slipping.reset(Pose{});
    QVERIFY(std::abs(slipping.step(Control(0.5, 0), 1.0).x(0) - 0.475) < 1e-9);

    SimulatorOptions n;
    n.noise = true;
    Simulator a(n), b(n);
    const Measurement ma = a.reset(Pose{}), mb = b.reset(Pose{});
    QCOMPARE(ma.x, mb.x);  // seeded: repeatable
    QVERIFY(ma.x.norm() > 0.0 && ma.x.norm() < 0.05);
    QVERIFY(a.truePose().norm() == 0.0);
  }

  void runnerPausesStepsAndStops() {
    Scenario s = *findScenario("forward-90");
    Simulator sim;
    // Paced at 30 times real time (10 ms a step): unpaced, the whole run can end before
    // the test gets to stop it.
    RunOptions paced;
    paced.paced = true;
    paced.speed = 30.0;
    ClosedLoopRunner runner(RunSettings{.scenario = s}, sim, paced);
    Counter counter;
    runner.addObserver(&counter);
    runner.pause();
    RunOutcome out;
    std::thread worker([&] { out = runner.run(); });
    QTRY_VERIFY(counter.started.load());
    QTRY_COMPARE(runner.state(), RunnerState::Paused);
    QCOMPARE(counter.steps.load(), 0);
    runner.stepOnce();
    QTRY_COMPARE(counter.steps.load(), 1);
    runner.stepOnce();
    runner.stepOnce();
    QTRY_COMPARE(counter.steps.load(), 3);
    QTest::qWait(50);
    QCOMPARE(counter.steps.load(), 3);  // paused again after the granted steps
    runner.resume();
    QTRY_VERIFY(counter.steps.load() > 10);
    runner.stop();
    worker.join();
    QVERIFY(counter.finished.load());
    QCOMPARE(int(out.end), int(RunEnd::Stopped));
    QVERIFY(out.steps < s.steps());
    QCOMPARE(int(runner.records().size()), counter.steps.load());
    QCOMPARE(sim.trueVelocity(), Control(0, 0));  // the plant ends at a standstill
  }

  // A plant that fails mid-run ends the run as a fault with the plant's message.
  void plantFaultEndsRun() {
    class Failing final : public Plant {
     public:
      std::string name() const override { return "failing"; }
      Measurement reset(const Pose&) override { return {}; }
      Measurement step(const Control&, double dt) override {
        Measurement m;
        m.t = (++n) * dt;
        m.ok = n < 3;
        m.error = "link lost";
        return m;
      }
      void stop() noexcept override { stopped = true; }
      int n = 0;
      bool stopped = false;
    } plant;
    ClosedLoopRunner runner(RunSettings{.scenario = *findScenario("forward-0")}, plant);
    const RunOutcome out = runner.run();
    QCOMPARE(int(out.end), int(RunEnd::Faulted));
    QCOMPARE(QString::fromStdString(out.message), QString("link lost"));
    QCOMPARE(out.steps, 3);
    QVERIFY(plant.stopped);
  }
};

QTEST_GUILESS_MAIN(TestSimulation)
#include "test_simulation.moc"
