// Driving by hand (core/control/manual_controller.hpp): whatever a person or a broken input
// asks for, the command stays finite and inside (21); it ramps to the target and back to a
// stop at its rate; and in the runner it drives the simulator, from another thread, with the
// error state (3) following the robot.
#include <QtTest>
#include <atomic>
#include <cmath>
#include <limits>
#include <thread>

#include "core/control/manual_controller.hpp"
#include "core/experiment/runner.hpp"
#include "core/scenario/catalogue.hpp"
#include "core/simulation/simulator.hpp"

using namespace wmr;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
const InputBounds kBounds{};  // the paper's (21)
const ParkingReference kRef(Pose{2.0, 2.0, 0.0});
}  // namespace

class TestManualController : public QObject {
  Q_OBJECT
 private slots:
  void commandStaysInsideBounds() {
    const double odd[] = {kNaN, kInf, -kInf, 1e308, -1e308, 5.0, -5.0, 0.3, -0.2, 4.9e-324, 0.0};
    for (double rate : {0.6, kNaN, kInf, -1.0, 1e9}) {
      auto command = std::make_shared<ManualCommand>(kBounds);
      ManualController c(command, 0.1, rate, rate);
      for (double a : odd) {
        for (double b : odd) {
          command->setTarget(Control(a, b));
          QVERIFY2(kBounds.contains(command->target(), 0.0), qPrintable(QString("target %1 %2").arg(a).arg(b)));
          command->nudge(a, b);
          QVERIFY(kBounds.contains(command->target(), 0.0));
          const StepResult r = c.solve(State::Zero(), 0.0, kRef);
          QVERIFY2(kBounds.contains(r.u, 0.0), qPrintable(QString("u for %1 %2 at rate %3").arg(a).arg(b).arg(rate)));
          QVERIFY(r.success() && !r.failed());
        }
      }
    }
  }

  void rampsToTheTargetAndBackToAStop() {
    auto command = std::make_shared<ManualCommand>(kBounds);
    ManualController c(command, 0.1, 0.6, 2.0);  // 0.06 m/s and 0.2 rad/s per step
    for (int i = 0; i < 3; ++i) command->nudge(0.1, 0.1);
    QVERIFY((command->target() - Control(0.3, 0.3)).norm() < 1e-12);
    StepResult r = c.solve(State::Zero(), 0.0, kRef);
    QVERIFY(std::abs(r.u(0) - 0.06) < 1e-12 && std::abs(r.u(1) - 0.2) < 1e-12);
    for (int k = 0; k < 10; ++k) r = c.solve(State::Zero(), 0.0, kRef);
    QVERIFY((r.u - Control(0.3, 0.3)).norm() < 1e-12);
    command->nudge(10.0, 10.0);  // far past (21): the bound
    QVERIFY(command->target() == Control(kBounds.v_max, kBounds.omega_max));
    command->release(true, true);
    QVERIFY(command->target() == Control(0.0, 0.0));
    r = c.solve(State::Zero(), 0.0, kRef);
    QVERIFY(r.u(0) > 0.2 && r.u(0) < 0.3);  // slowing, not stopped at once
    for (int k = 0; k < 10; ++k) r = c.solve(State::Zero(), 0.0, kRef);
    QVERIFY(r.u == Control(0.0, 0.0));
    c.reset();
    command->setTarget(Control(-1.0, 0.0));
    QCOMPARE(command->target()(0), kBounds.v_min);
  }

  // The runner drives the simulator with it while another thread moves the target, broken
  // values among them, until step 10; then the person asks for (0.5, 0.3). Every control the
  // plant saw was inside (21), and the robot moved with its error (3) changing.
  void drivesTheSimulatorFromAnotherThread() {
    Scenario s = *findScenario("forward-90");
    s.dt = 0.1;
    s.duration = 3.0;
    Simulator sim;
    auto command = std::make_shared<ManualCommand>(s.bounds);
    std::vector<RunLane> lanes;
    lanes.emplace_back(RunSettings{.scenario = s}, sim, std::make_unique<ManualController>(command, s.dt));
    ClosedLoopRunner runner(std::move(lanes));
    std::atomic<bool> hammer{true}, settled{false};
    struct Gate final : RunObserver {
      std::atomic<bool>* hammer;
      std::atomic<bool>* settled;
      void onStep(int, const StepRecord& r) override {
        if (r.k != 10) return;
        *hammer = false;
        while (!*settled) std::this_thread::yield();
      }
    } gate;
    gate.hammer = &hammer;
    gate.settled = &settled;
    runner.addObserver(&gate);
    std::thread person([&] {
      const double odd[] = {kNaN, 0.4, kInf, 1e300, -kInf, -1e300};
      for (int i = 0; hammer; ++i) {
        command->setTarget(Control(odd[i % 6], odd[(i + 1) % 6]));
        command->nudge(odd[(i + 2) % 6], odd[(i + 3) % 6]);
        std::this_thread::yield();
      }
      command->setTarget(Control(0.5, 0.3));
      settled = true;
    });
    const RunOutcome out = runner.run();
    person.join();
    QCOMPARE(out.end, RunEnd::Completed);
    const auto& rec = runner.records();
    QCOMPARE(int(rec.size()), s.steps());
    for (const StepRecord& r : rec) QVERIFY(s.bounds.contains(r.u, 0.0));
    QVERIFY((rec.back().x - rec.front().x).head<2>().norm() > 0.2);
    QVERIFY((rec.back().xe - rec.front().xe).norm() > 0.2);
    QVERIFY(std::abs(rec.back().u(0) - 0.5) < 1e-12);
  }
};

QTEST_GUILESS_MAIN(TestManualController)
#include "test_manual_controller.moc"
