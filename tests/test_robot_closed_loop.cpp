// The paper's forward parking to (2, 2, pi/2) on a Pioneer over a real loopback TCP socket:
// the NMPC, the closed-loop runner and PioneerPlant against the in-process emulator, both
// stabilizing designs, paced by the robot's 100 ms SIP cycle.
#include <QtTest>

#include "core/experiment/metrics.hpp"
#include "core/experiment/runner.hpp"
#include "core/robot/emulator.hpp"
#include "core/robot/pioneer_plant.hpp"
#include "core/scenario/catalogue.hpp"
#include "tests/untimed.hpp"

using namespace wmr;
using wmr::testing::untimedRun;

class TestRobotClosedLoop : public QObject {
  Q_OBJECT
 private slots:
  void forwardParkingOverTcp_data() {
    QTest::addColumn<int>("design");
    QTest::addColumn<double>("maxPosition");
    QTest::newRow("equality") << int(TerminalDesign::Equality) << 0.02;
    QTest::newRow("region") << int(TerminalDesign::Region) << 0.07;
  }
  void forwardParkingOverTcp() {
    QFETCH(int, design);
    QFETCH(double, maxPosition);
    pioneer::EmulatorOptions eo;
    eo.port = 0;  // any free port
    pioneer::PioneerEmulator emu(eo);
    emu.start();

    Scenario s = *findScenario("forward-90");
    s.design = TerminalDesign(design);
    s.duration = 16.0;  // real time: the robot parks in about 12 s
    auto plant = pioneer::makePioneerPlant(emu.address(), s.bounds);
    ClosedLoopRunner runner(s, *plant, untimedRun());
    const RunOutcome out = runner.run();
    QVERIFY2(out.end == RunEnd::Completed, out.message.c_str());
    const RunMetrics m = computeMetrics(s, runner.records(), out);
    qInfo("%s over TCP: x_e = (%.1f mm, %.1f mm, %.4f rad), C median %.2f ms, %d steps",
          toString(s.design).data(), m.finalError(0) * 1000, m.finalError(1) * 1000,
          m.finalError(2), m.solveMs.median, m.steps);
    QVERIFY2(m.finalPositionError < maxPosition, qPrintable(QString::number(m.finalPositionError)));
    QVERIFY(std::abs(m.finalError(2)) < 0.05);
    QVERIFY(m.controlsInsideBounds);

    const pioneer::EmulatorStatistics st = emu.statistics();
    QVERIFY(st.velocityCommands > 0);
    QVERIFY(st.maxAbsMmPerSecond <= 600);  // (21) on the wire: v_max = 0.6 m/s
    QCOMPARE(st.badChecksums, std::uint64_t(0));
    plant.reset();  // the plant's destructor stops the robot and closes the link
    QTRY_VERIFY_WITH_TIMEOUT(!emu.statistics().clientConnected, 3000);
    QCOMPARE(emu.statistics().command.mmPerSecond, 0);
  }
};

QTEST_GUILESS_MAIN(TestRobotClosedLoop)
#include "test_robot_closed_loop.moc"
