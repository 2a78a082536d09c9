// The paper's forward parking to (2, 2, pi/2) on a Pioneer over a real loopback TCP socket:
// the NMPC, the closed-loop runner and PioneerPlant against the in-process emulator, both
// stabilizing designs, paced by the robot's 100 ms SIP cycle.
#include <QtTest>

#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/experiment/runner.hpp"
#include "core/robot/emulator.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/scenario/catalogue.hpp"
#include "tests/robot_test_support.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimedRun;

class TestRobotClosedLoop : public QObject {
  Q_OBJECT
 private slots:
  void forwardParkingOverTcp_data() {
    QTest::addColumn<int>("design");
    QTest::addColumn<double>("maxPosition");
    QTest::newRow("equality") << TerminalDesign::Equality.index() << 0.02;
    QTest::newRow("region") << TerminalDesign::Region.index() << 0.07;
  }
  void forwardParkingOverTcp() {
    QFETCH(int, design);
    QFETCH(double, maxPosition);
    pioneer::EmulatorOptions eo;
    eo.port = 0;  // any free port
    pioneer::PioneerEmulator emu(eo);
    emu.start();

    Scenario s = *findScenario("forward-90");
    s.design = TerminalDesign::at(design);
    s.duration = 16.0;  // real time: the robot parks in about 12 s
    auto plant = pioneer::makePioneerPlant(emu.address(), s.bounds);
    ClosedLoopRunner runner(untimedRun(s), *plant);
    const RunOutcome out = runner.run();
    QVERIFY2(out.end == RunEnd::Completed, out.message.c_str());
    const RunMetrics m = computeMetrics(s, runner.records(), out);
    qInfo("%s over TCP: x_e = (%.1f mm, %.1f mm, %.4f rad), C median %.2f ms, %d steps",
          toString(s.design).data(), m.finalError(0) * 1000, m.finalError(1) * 1000,
          m.finalError(2), m.solveMs.median, m.steps);
    QVERIFY2(m.finalPositionError < maxPosition, qPrintable(QString::number(m.finalPositionError)));
    QVERIFY(std::abs(m.finalError(2)) < 0.05);
    QCOMPARE(m.plansOutsideBounds, 0);  // the solver kept (21) itself, before any clamp

    const pioneer::EmulatorStatistics st = emu.statistics();
    QVERIFY(st.velocityCommands > 0);
    QVERIFY(st.maxAbsMmPerSecond <= 600);  // (21) on the wire: v_max = 0.6 m/s
    QCOMPARE(st.badChecksums, std::uint64_t(0));
    plant.reset();  // the plant's destructor stops the robot and closes the link
    QTRY_VERIFY_WITH_TIMEOUT(!emu.statistics().clientConnected, 3000);
    QCOMPARE(emu.statistics().command.mmPerSecond, 0);
  }

  // A link that freezes mid-run (no SIP, socket open): the run ends as "lost the robot", in
  // the documented order on the wire, and its outcome keeps the last command sent (the robot
  // was driving) apart from the robot's last report.
  void lostRobotKeepsTheLastCommand() {
    pioneer::EmulatorOptions eo;
    eo.port = 0;
    eo.muteAfter = std::chrono::milliseconds(2500);
    pioneer::PioneerEmulator emu(eo);
    emu.start();
    Scenario s = *findScenario("circle");
    s.design = TerminalDesign::Region;
    s.duration = 10.0;
    auto plant = pioneer::makePioneerPlant(emu.address(), s.bounds);
    ClosedLoopRunner runner(untimedRun(s), *plant);
    const RunOutcome out = runner.run();
    QVERIFY(verdictOf(out) == RunVerdict::LostRobot);
    QVERIFY2(describeOutcome(out).rfind("lost the robot: ", 0) == 0, describeOutcome(out).c_str());
    QVERIFY2(out.lastCommand.norm() > 0.05, qPrintable(QString("%1 %2").arg(out.lastCommand(0)).arg(out.lastCommand(1))));
    QVERIFY(out.lastCommand.allFinite() && s.bounds.contains(out.lastCommand));
    QVERIFY2(out.steps >= 5, qPrintable(QString::number(out.steps)));
    QTRY_COMPARE_WITH_TIMEOUT(emu.statistics().closedByClient, std::uint64_t(1), 2000);
    const QString order = pioneer::testing::stopOrder(emu.statistics());
    QVERIFY2(order.isEmpty(), qPrintable(order));
  }
};

QTEST_GUILESS_MAIN(TestRobotClosedLoop)
#include "test_robot_closed_loop.moc"
