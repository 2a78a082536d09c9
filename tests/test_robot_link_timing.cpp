// The link of a Pioneer-protocol simulator reproduced by pioneer-emu (100.72 ms SIPs, a
// 2-cycle command latency, whole mm/s and deg/s, the heading in 0.018 rad steps) and the
// loop's answer to it (docs/robot.md, "Timing of the link"): the emulator's options, the
// client's estimate of the period, the measured command delay, and closed loops over
// loopback TCP with the link's handling off (the error jumps as on AMRISim) and on (the
// band of the simulator). Generous bounds: the exact figures are bench-link's.
#include <QtTest>

#include <future>

#include "core/experiment/metrics.hpp"
#include "core/experiment/run_verdict.hpp"
#include "core/robot/emulated_robot.hpp"
#include "tests/link_support.hpp"
#include "tests/robot_test_support.hpp"

using namespace wmr;
using namespace wmr::pioneer;
using wmr::testing::LinkFigures;
using wmr::testing::LinkParts;

namespace {

EmulatedRobot laggingRobot() {
  EmulatedRobotOptions o = wmr::testing::laggingLink().robot;
  o.factors = *ConversionFactors::forSubclass("p3at");
  o.watchdog = std::chrono::milliseconds(0);
  return EmulatedRobot(o);
}

}  // namespace

class TestRobotLinkTiming : public QObject {
  Q_OBJECT
 private slots:
  // --command-latency 2: a VEL takes effect in the third cycle after it arrived, not the
  // first; a stop is not delayed.
  void commandTakesEffectCyclesLater() {
    EmulatedRobot robot = laggingRobot();
    const auto now = EmulatedRobot::Clock::now();
    robot.setEnabled(true);
    QVERIFY(robot.setVelocity(300));
    QCOMPARE(robot.command().mmPerSecond, 300);
    for (int cycle = 0; cycle < 2; ++cycle) {
      robot.tick(now);
      QCOMPARE(robot.applied().mmPerSecond, 0);
      QCOMPARE(robot.trueVelocity()(0), 0.0);
    }
    robot.tick(now);
    QCOMPARE(robot.applied().mmPerSecond, 300);
    QVERIFY(std::abs(robot.trueVelocity()(0) - 0.3) < 1e-12);
    robot.stopMotion();
    QCOMPARE(robot.applied().mmPerSecond, 0);
  }

  // --heading-step 0.018 and a fractional --cycle: the SIP's heading is a multiple of the
  // step (to the field's own unit), the CONFIG packet's cycle byte is the rounded period.
  void headingInStepsAndFractionalCycle() {
    EmulatedRobot robot = laggingRobot();
    const auto now = EmulatedRobot::Clock::now();
    robot.setEnabled(true);
    robot.setRotVelocity(11);
    const double unit = ConversionFactors::forSubclass("p3at")->angleConv;
    int distinct = 0;
    double last = 1e9;
    for (int i = 0; i < 30; ++i) {
      robot.tick(now);
      const double th = robot.sip().thpos * unit;
      const double off = std::abs(th - 0.018 * std::round(th / 0.018));
      QVERIFY2(off <= unit, qPrintable(QString("heading %1 rad is %2 off a step").arg(th).arg(off)));
      if (th != last) ++distinct;
      last = th;
    }
    QVERIFY(distinct >= 10);  // it turns: 11 deg/s over 3 s is 0.58 rad, 32 steps
    QCOMPARE(int(robot.config("pioneer-emu", "p3at").sipCycleMs), 101);
    QVERIFY(std::abs(robot.time() - 30 * 0.10072) < 1e-9);  // the simulator steps the cycle
  }

  // The client's online estimate: the emulator's 100.72 ms, not the nominal 100.
  void clientEstimatesThePeriod() {
    EmulatorOptions eo = wmr::testing::laggingLink();
    eo.log = wmr::pioneer::testing::emulatorOptions().log;
    PioneerEmulator emu(eo);
    emu.start();
    PioneerClient client(wmr::pioneer::testing::clientOptions());
    client.connect(parseRobotEndpoint(emu.address()));
    RobotSnapshot s = client.latest();
    const auto until = Clock::now() + std::chrono::seconds(4);
    while (s.sequence < 35 && Clock::now() < until) s = client.waitForSip(s.sequence, until);
    QVERIFY2(s.sequence >= 35, qPrintable(QString::number(s.sequence)));
    qInfo("period %.3f ms, jitter %.3f ms after %llu SIPs", s.period * 1000, s.jitter * 1000,
          static_cast<unsigned long long>(s.sequence));
    QVERIFY2(std::abs(s.period - 0.10072) < 0.0005, qPrintable(QString::number(s.period, 'g', 8)));
    QVERIFY(s.jitter >= 0.0 && s.jitter < 0.02);
    client.close();
  }

  // A step command at rest, timed: the 2-cycle latency shows as 0.1-0.2 s (two cycles less
  // the one in which the SIP's motion began), none without latency.
  void delayIsMeasuredFromAStep_data() {
    QTest::addColumn<int>("latency");
    QTest::addColumn<double>("lo");
    QTest::addColumn<double>("hi");
    QTest::newRow("2 cycles") << 2 << 0.07 << 0.26;
    QTest::newRow("none") << 0 << 0.0 << 0.04;
  }
  void delayIsMeasuredFromAStep() {
    QFETCH(int, latency);
    QFETCH(double, lo);
    QFETCH(double, hi);
    EmulatorOptions eo = wmr::testing::laggingLink();
    eo.robot.commandLatencyCycles = latency;
    PioneerEmulator emu(eo);
    emu.start();
    auto plant = makePioneerPlant(emu.address(), InputBounds{});
    const Measurement m = plant->reset(Pose{});
    QVERIFY2(m.ok, m.error.c_str());
    QCOMPARE(plant->defaultCommandDelay(0.2), 0.0);  // the peer named pioneer-emu
    const double d = plant->measureCommandDelay();
    qInfo("latency %d cycles: measured delay %.1f ms", latency, d * 1000);
    QVERIFY2(d >= lo && d <= hi, qPrintable(QString::number(d)));
    QVERIFY(emu.statistics().maxAbsMmPerSecond <= 100);
  }

  // The runs: circle and eight, both designs, on the lagging link. Off, the error
  // jumps by tens of mm whenever a step sees one SIP instead of two; on, it stays in a band
  // of a few mm. The eight runs at the same time as the circle, each on its own emulator.
  void trackingOnTheLaggingLink() {
    struct Case {
      std::string scenario;
      TerminalDesign design;
      bool on;
      std::future<LinkFigures> result;
    };
    std::vector<Case> cases;
    for (const char* sc : {"circle", "eight"})
      for (TerminalDesign d : {TerminalDesign::Equality, TerminalDesign::Region})
        for (bool on : {false, true}) {
          if (std::string(sc) == "eight" && !on) continue;  // the circle shows the jumps
          LinkParts p;
          p.age = p.delay = p.grid = p.round = on;
          cases.push_back({sc, d, on, std::async(std::launch::async, [=] {
                             return wmr::testing::runOnLink(sc, d, p, RunOptions{}, 25.0);
                           })});
        }
    for (Case& c : cases) {
      const LinkFigures f = c.result.get();
      const QString what = QString("%1 %2 %3: max error after 10 s %4 mm, max jump %5 mm")
                               .arg(QString::fromStdString(c.scenario), toString(c.design).data(),
                                    c.on ? "on" : "off")
                               .arg(f.maxError * 1000, 0, 'f', 1)
                               .arg(f.maxJump * 1000, 0, 'f', 1);
      qInfo("%s", qPrintable(what));
      QVERIFY2(f.outcome.end == RunEnd::Completed, f.outcome.message.c_str());
      bool inside = true;
      const InputBounds bounds = findScenario(c.scenario)->bounds;
      for (const StepRecord& r : f.records) inside = inside && r.u.allFinite() && bounds.contains(r.u, 0.0);
      QVERIFY(inside);
      if (c.on) {
        QVERIFY2(f.maxError <= 0.015, qPrintable(what));
        QVERIFY2(f.maxJump <= 0.010, qPrintable(what));
        QVERIFY2(std::abs(f.period - 0.10072) < 0.001, qPrintable(QString::number(f.period)));
      } else {
        QVERIFY2(f.maxError >= 0.025 && f.maxJump >= 0.020, qPrintable(what));
      }
    }
  }

  // Parking on the same link: the final errors with the handling on are no worse than
  // without it (a few mm of slack for the link's timing).
  void parkingOnTheLaggingLink() {
    std::vector<std::pair<std::string, std::future<LinkFigures>>> runs;
    for (const char* sc : {"forward-90", "parallel-0"})
      for (bool on : {false, true}) {
        LinkParts p;
        p.age = p.delay = p.grid = p.round = on;
        runs.emplace_back(std::string(sc) + (on ? " on" : " off"), std::async(std::launch::async, [=] {
                            return wmr::testing::runOnLink(sc, TerminalDesign::Equality, p, RunOptions{}, 20.0);
                          }));
      }
    double offError = 0.0;
    for (auto& [name, fut] : runs) {
      const LinkFigures f = fut.get();
      QVERIFY2(f.outcome.end == RunEnd::Completed, f.outcome.message.c_str());
      const double e = f.records.empty() ? 1.0 : f.records.back().xe.head<2>().norm();
      qInfo("%s: final position error %.1f mm", name.c_str(), e * 1000);
      if (name.ends_with(" off")) offError = e;
      else QVERIFY2(e <= offError + 0.005, qPrintable(QString("%1 vs %2").arg(e).arg(offError)));
    }
  }
};

QTEST_APPLESS_MAIN(TestRobotLinkTiming)
#include "test_robot_link_timing.moc"
